/****************************************************************************
 *
 *   Copyright (c) 2026 The PIDFTPPC project authors. All rights reserved.
 *
 * Redistribution and use in source and binary forms, with or without
 * modification, are permitted provided that the following conditions
 * are met:
 *
 * 1. Redistributions of source code must retain the above copyright
 *    notice, this list of conditions and the following disclaimer.
 * 2. Redistributions in binary form must reproduce the above copyright
 *    notice, this list of conditions and the following disclaimer in
 *    the documentation and/or other materials provided with the
 *    distribution.
 * 3. Neither the name of the copyright holder nor the names of its
 *    contributors may be used to endorse or promote products derived
 *    from this software without specific prior written permission.
 *
 * THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS
 * "AS IS" AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT
 * LIMITED TO, THE IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS
 * FOR A PARTICULAR PURPOSE ARE DISCLAIMED. IN NO EVENT SHALL THE
 * COPYRIGHT OWNER OR CONTRIBUTORS BE LIABLE FOR ANY DIRECT, INDIRECT,
 * INCIDENTAL, SPECIAL, EXEMPLARY, OR CONSEQUENTIAL DAMAGES (INCLUDING,
 * BUT NOT LIMITED TO, PROCUREMENT OF SUBSTITUTE GOODS OR SERVICES; LOSS
 * OF USE, DATA, OR PROFITS; OR BUSINESS INTERRUPTION) HOWEVER CAUSED
 * AND ON ANY THEORY OF LIABILITY, WHETHER IN CONTRACT, STRICT
 * LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE) ARISING IN
 * ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE
 * POSSIBILITY OF SUCH DAMAGE.
 *
 ****************************************************************************/

#include "controller_type.hpp"

#include <cstring>

namespace ftppc
{
namespace
{

#if FTPPC_BASELINES
const char *const kNames[] = {"pidftppc", "pidftppc_literal", "bsc", "bsc_soft", "cascade"};
#else
const char *const kNames[] = {"pidftppc"};
#endif
static_assert(sizeof(kNames) / sizeof(kNames[0]) == static_cast<int>(ControllerType::Count), "one name per type");

}  // namespace

const char *controllerName(ControllerType t)
{
	const int i = static_cast<int>(t);
	return (i >= 0 && i < static_cast<int>(ControllerType::Count)) ? kNames[i] : "unknown";
}

bool controllerFromName(const char *name, ControllerType &out)
{
	if (name == nullptr) { return false; }

	for (int i = 0; i < static_cast<int>(ControllerType::Count); i++) {
		if (std::strcmp(name, kNames[i]) == 0) {
			out = static_cast<ControllerType>(i);
			return true;
		}
	}

	return false;
}

}  // namespace ftppc
