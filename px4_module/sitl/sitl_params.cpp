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

#include "sitl_params.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>

#include "controller_type.hpp"

namespace ftppc_sitl
{

namespace
{

// Rows owned by the shell, after the core's and the fault-injection part's. PX4 spells failure injection this way and
// MAVSDK's failure plugin reads it.
const ftppc::ParamInfo kShellParams[] = {
	{
		"SYS_FAILURE_EN", "Enable failure injection (MAV_CMD_INJECT_FAILURE)", ftppc::ParamType::Int32,
		0.f, 0.f, 1.f, ""
	},
};
constexpr size_t kShellParamCount = sizeof(kShellParams) / sizeof(kShellParams[0]);
constexpr size_t kSysFailureEn = 0;

bool sameName(const char *a, const char *b)
{
	return std::strncmp(a, b, 16) == 0;  // MAVLink ids are 16 chars, not always terminated
}

}  // namespace

size_t ParamTable::count() const
{
	return ftppc::paramCount() + ftppc::faultParamCount() + kShellParamCount;
}

const ftppc::ParamInfo &ParamTable::info(size_t index) const
{
	const size_t core = ftppc::paramCount();
	const size_t fault = core + ftppc::faultParamCount();

	if (index < core) {
		return ftppc::paramInfo(index);
	}

	return index < fault ? ftppc::faultParamInfo(index - core) : kShellParams[index - fault];
}

int ParamTable::index(const char *name) const
{
	for (size_t i = 0; i < count(); ++i) {
		if (sameName(info(i).name, name)) {
			return static_cast<int>(i);
		}
	}

	return -1;
}

float ParamTable::get(size_t index) const
{
	const size_t core = ftppc::paramCount();

	if (index < core) {
		return ftppc::getParam(_stack, index);
	}

	if (index < core + ftppc::faultParamCount()) {
		return ftppc::getFaultParam(_fault, index - core);
	}

	return static_cast<float>(_sys_failure_en);  // the only shell row (kSysFailureEn)
}

bool ParamTable::set(size_t index, float value)
{
	if (index >= count() || !std::isfinite(value)) {
		return false;
	}

	const size_t core = ftppc::paramCount();

	if (index < core) {
		return ftppc::setParam(_stack, index, value);  // range and whole-number rules are the core's
	}

	if (index < core + ftppc::faultParamCount()) {
		return ftppc::setFaultParam(_fault, index - core, value);
	}

	static_assert(kSysFailureEn == 0, "one shell row");
	const ftppc::ParamInfo &row = info(index);

	if (std::nearbyint(value) != value || value < row.min_value || value > row.max_value) {
		return false;
	}

	_sys_failure_en = static_cast<int32_t>(value);
	return true;
}

SetResult ParamTable::setFromText(const char *name, const char *value_text)
{
	const int i = index(name);

	if (i < 0 || std::strlen(name) > 16) {
		return SetResult::UnknownName;
	}

	errno = 0;
	char *end = nullptr;
	const float value = std::strtof(value_text, &end);

	if (end == value_text || *end != '\0' || errno == ERANGE || !std::isfinite(value)) {
		return SetResult::NotANumber;
	}

	if (isInt(static_cast<size_t>(i)) && std::nearbyint(value) != value) {
		return SetResult::NotAnInteger;
	}

	return set(static_cast<size_t>(i), value) ? SetResult::Ok : SetResult::OutOfRange;
}

// --param NAME=VALUE words and --controller into the working parameters.
bool applyArguments(const SitlOptions &opt, ParamTable &table, ftppc::StackParams &params)
{
	for (int k = 0; k < opt.param_count; ++k) {
		char name[64] = {};
		const char *arg = opt.param_args[k];
		const char *eq = std::strchr(arg, '=');
		const size_t len = static_cast<size_t>(eq - arg);

		if (len >= sizeof(name)) {
			std::fprintf(stderr, "ftppc_sitl: --param %s: name too long\n", arg);
			return false;
		}

		std::memcpy(name, arg, len);
		const SetResult r = table.setFromText(name, eq + 1);

		if (r == SetResult::Ok) {
			continue;
		}

		const int i = table.index(name);

		switch (r) {
		case SetResult::UnknownName:
			std::fprintf(stderr, "ftppc_sitl: --param %s: unknown parameter '%s' (see --list-params)\n", arg, name);
			break;

		case SetResult::NotANumber:
			std::fprintf(stderr, "ftppc_sitl: --param %s: '%s' is not a number\n", arg, eq + 1);
			break;

		case SetResult::NotAnInteger:
			std::fprintf(stderr, "ftppc_sitl: --param %s: %s is an integer parameter\n", arg, name);
			break;

		default:
			std::fprintf(stderr, "ftppc_sitl: --param %s: outside %g..%g\n", arg,
				     static_cast<double>(table.info(static_cast<size_t>(i)).min_value),
				     static_cast<double>(table.info(static_cast<size_t>(i)).max_value));
			break;
		}

		return false;
	}

	if (opt.controller != nullptr) {
		ftppc::ControllerType type;

		if (!ftppc::controllerFromName(opt.controller, type)) {
			std::fprintf(stderr, "ftppc_sitl: --controller: unknown controller '%s' (known:", opt.controller);

			for (int c = 0; c < static_cast<int>(ftppc::ControllerType::Count); ++c) {
				std::fprintf(stderr, " %s", ftppc::controllerName(static_cast<ftppc::ControllerType>(c)));
			}

			std::fprintf(stderr, ")\n");
			return false;
		}

		params.controller = static_cast<int32_t>(type);
	}

	return true;
}

}  // namespace ftppc_sitl
