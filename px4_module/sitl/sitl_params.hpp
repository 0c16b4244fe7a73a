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

// The parameter table ftppc_sitl serves over MAVLink: every row of the core's table
// (indices 0..paramCount()-1, same order), then the fault-injection part's (FTC_FLT_*),
// then the rows the shell itself owns (SYS_FAILURE_EN, as in PX4). Values live in the
// core's StackParams, the fault-injection part's FaultParams and here.
#pragma once

#include <cstddef>
#include <cstdint>

#include "fault_params.hpp"
#include "sitl_options.hpp"
#include "param_table.hpp"
#include "stack_params.hpp"

namespace ftppc_sitl
{

enum class SetResult { Ok, UnknownName, OutOfRange, NotANumber, NotAnInteger };

class ParamTable
{
public:
	ParamTable(ftppc::StackParams &stack_params, ftppc::FaultParams &fault_params)
		: _stack(stack_params), _fault(fault_params) {}

	size_t count() const;
	const ftppc::ParamInfo &info(size_t index) const;
	int index(const char *name) const;   // -1 if unknown; name need not be 0-terminated at 16
	float get(size_t index) const;
	bool set(size_t index, float value); // false if out of range or (Int32) not whole
	bool isInt(size_t index) const { return info(index).type == ftppc::ParamType::Int32; }

	// Text form, for --param NAME=VALUE.
	SetResult setFromText(const char *name, const char *value_text);

	bool failureInjectionEnabled() const { return _sys_failure_en != 0; }
	const ftppc::FaultParams &faultParams() const { return _fault; }

private:
	ftppc::StackParams &_stack;
	ftppc::FaultParams &_fault;
	int32_t _sys_failure_en{0};
};

// The --param NAME=VALUE words and --controller of `opt` into the working parameters; false,
// with the reason on stderr, on an unknown name, a bad value or an unknown controller.
bool applyArguments(const SitlOptions &opt, ParamTable &table, ftppc::StackParams &params);

}  // namespace ftppc_sitl
