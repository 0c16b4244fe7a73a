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


// The harness's per-step plant side in compiled code: one controller step of the lockstep
// loop reads the JSBSim airframe's state nodes, checks it for a crash or divergence, turns it
// into what PX4 reads from a simulator (the sensor model: HIL_STATE_QUATERNION,
// FTPPC_REFERENCE, WIND_COV, HIL_SENSOR, HIL_GPS, framed as MAVLink 2), and applies the
// autopilot's HIL_ACTUATOR_CONTROLS to the airframe, which it then steps. Every harness path
// takes its frames from here: the embedded ftppc_sitl (the exchange a function call, the whole
// loop here: ftc_stepper_fly), the spawned one and PX4 (the harness does the socket I/O between
// ftc_stepper_frames and ftc_stepper_apply).
//
// JSBSim is the Python module's own (jsbsim/_jsbsim.so, loaded by `import jsbsim`): its C++
// members are called through the symbols that library exports, on the objects behind the
// Python wrappers (ftc_hil.plant.native). No heap after ftc_stepper_open, fixed sizes.
#pragma once

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define FTC_STEPPER_API __attribute__((visibility("default")))

// The plant state as the harness's PlantState (ftc_hil.plant.state) has it, flattened in its
// field order: time, q (w x y z), rates, NED velocity, specific force, lat, lon, alt, airspeed,
// alpha, beta, gamma, euler, surfaces, throttle, pressure, temperature, density, qbar, wind,
// body velocity, its derivative.
#define FTC_STEPPER_STATE_SIZE 41
// JSBSim properties read per step, in ftc_hil.plant.jsbsim_plant's _STATE_PROPS order.
#define FTC_STEPPER_STATE_NODES 38
#define FTC_STEPPER_CONTROL_NODES 4
#define FTC_STEPPER_LOG_COLUMNS 23   // ftc_hil.run.run_log.PLANT_COLUMNS
#define FTC_STEPPER_COMMAND_SIZE 4   // mu, alpha, beta [rad], airspeed [m/s]
#define FTC_STEPPER_MT_WORDS 624     // CPython's random.Random state (MT19937)

// What a step ended with (ftc_stepper_fly, ftc_stepper_read, ftc_stepper_apply).
enum ftc_stepper_event {
	FTC_STEPPER_OK = 0,
	FTC_STEPPER_CRASHED = 1,        // altitude reached zero
	FTC_STEPPER_NON_FINITE = 2,     // a non-finite plant state
	FTC_STEPPER_PLANT_DIVERGED = 3, // JSBSim's airspeed not finite after the step
	FTC_STEPPER_LINK_ERROR = 4,     // the exchange failed (the autopilot says why)
	FTC_STEPPER_LINK_SILENT = 5,    // the answer held no HIL_ACTUATOR_CONTROLS
	FTC_STEPPER_JSBSIM_ERROR = 6,   // JSBSim threw in Run()
};

typedef struct ftc_stepper_config {
	const char *jsbsim_library;     // path of the loaded jsbsim/_jsbsim.so
	void *fdm;                      // JSBSim::FGFDMExec*
	void *state_nodes[FTC_STEPPER_STATE_NODES];     // SGPropertyNode*
	void *control_nodes[FTC_STEPPER_CONTROL_NODES]; // aileron, elevator, rudder, throttle commands
	uint32_t plant_steps_per_control;
	// units (ftc_hil.plant.units, airframe.STANDARD_GRAVITY_MPS2)
	double ft_m, psf_pa, rankine_k, slugft3_kgpm3, g0_mps2;
	// link
	uint8_t system_id, component_id;
	uint64_t dt_us;
	uint32_t gps_every;
	int32_t wind_every_step;        // the total wind goes out every step (turbulence, true estimate)
	double steady_wind_ned_mps[3];
	// sensors (ftc_hil.plant.sensors.SensorConfig)
	double mag_field_ned_gauss[3];
	double earth_rate_radps;
	double gyro_count_radps;
	uint16_t eph, epv;
	uint8_t satellites, sensor_id;
	// noise (ftc_hil.plant.sensors.NoiseConfig): accel, gyro, mag, abs pressure, diff pressure, temperature
	int32_t noise;
	double noise_sd[6];
	uint32_t mt_state[FTC_STEPPER_MT_WORDS];   // random.Random(seed).getstate()
	uint32_t mt_index;
	int32_t gauss_next_valid;
	double gauss_next;
	// the flight: commands (n x 4) in, the log out (n x 23 plant rows, n FTPPC_STATUS payloads, n present flags)
	size_t steps;
	const double *commands;
	double *log_rows;
	uint8_t *status_rows;
	uint8_t *status_present;
} ftc_stepper_config;

typedef struct ftc_plant_stepper ftc_plant_stepper;

// ftppc_sitl_embedded_exchange's signature (px4_module/sitl/sitl_embedded.h).
typedef long (*ftc_stepper_exchange_fn)(void *autopilot, const uint8_t *in, size_t size, uint8_t *out,
					size_t capacity);

// NULL with one line in error if JSBSim's symbols are missing or the pointers do not read
// what jsbsim's Python API reads (ftc_stepper_check).
FTC_STEPPER_API ftc_plant_stepper *ftc_stepper_open(const ftc_stepper_config *config, char *error,
		size_t error_size);
FTC_STEPPER_API void ftc_stepper_close(ftc_plant_stepper *stepper);

// The value of state node i (then control node i - FTC_STEPPER_STATE_NODES) and JSBSim's simulation time, through the C++ members: the Python
// side compares them with its own reads before trusting the pointers.
FTC_STEPPER_API double ftc_stepper_node_value(const ftc_plant_stepper *stepper, size_t i);
FTC_STEPPER_API double ftc_stepper_sim_time(const ftc_plant_stepper *stepper);

// Reads the plant's state now into state (FTC_STEPPER_STATE_SIZE); returns OK, CRASHED or NON_FINITE.
FTC_STEPPER_API int ftc_stepper_read(ftc_plant_stepper *stepper, double *state);

// The state read last (by ftc_stepper_read or ftc_stepper_fly).
FTC_STEPPER_API void ftc_stepper_last_state(const ftc_plant_stepper *stepper, double *state);

// One step's frames from state, sent as step k (the GPS on every gps_every-th k) with command
// (FTC_STEPPER_COMMAND_SIZE): returns their length in out, -1 if capacity is too small. Counts
// the step as sent (time_usec, sequence numbers, noise draws).
FTC_STEPPER_API long ftc_stepper_frames(ftc_plant_stepper *stepper, const double *state, uint64_t k,
					const double *command, uint8_t *out, size_t capacity);

// After step k's exchange: logs row k (the state last read) and its FTPPC_STATUS payload
// (NULL: none), applies the HIL_ACTUATOR_CONTROLS payload (NULL: the controls stay) and steps
// the plant. Returns OK, PLANT_DIVERGED or JSBSIM_ERROR.
FTC_STEPPER_API int ftc_stepper_apply(ftc_plant_stepper *stepper, size_t k, const uint8_t *status,
				      size_t status_size, const uint8_t *actuators, size_t actuators_size);

// Steps k_from .. k_to - 1 in strict lockstep with an autopilot called in this process: each
// one read, checked, framed, exchanged, logged, applied and stepped. Returns the step it stopped
// at (k_to when every step was flown) and the event there in *event.
FTC_STEPPER_API size_t ftc_stepper_fly(ftc_plant_stepper *stepper, size_t k_from, size_t k_to,
				       ftc_stepper_exchange_fn exchange, void *autopilot, int *event);

// Steps sent so far (held ones included) and log rows written.
FTC_STEPPER_API uint64_t ftc_stepper_sent_steps(const ftc_plant_stepper *stepper);
FTC_STEPPER_API size_t ftc_stepper_rows(const ftc_plant_stepper *stepper);
// Frames the answers held whose CRC did not match (skipped).
FTC_STEPPER_API uint64_t ftc_stepper_crc_errors(const ftc_plant_stepper *stepper);

#ifdef __cplusplus
}
#endif
