// The event loop of ftppc_sitl: one thread, one poll() over the simulator's TCP socket and
// the GCS UDP socket, plus wall-clock timers (heartbeat, telemetry, connect retries, link
// watchdog). Every wait is bounded, so a lost simulator ends the loop with exit status 3.
#pragma once

#include <csignal>

#include "control_stack.hpp"
#include "gcs_server.hpp"
#include "gcs_signing.hpp"
#include "links.hpp"
#include "surface_fault_stage.hpp"
#include "sim_bridge.hpp"
#include "sitl_options.hpp"
#include "sitl_params.hpp"
#include "stack_params.hpp"

namespace ftppc_sitl {

constexpr int kExitOk = 0;
constexpr int kExitBadArguments = 2;
constexpr int kExitLinkFailure = 3;

class SitlLoop {
public:
	SitlLoop(const SitlOptions &options, ParamTable &table, ftppc::StackParams &params);

	// Runs until `stop_signal` becomes non-zero (exit 0) or the link fails (exit 3);
	// returns the process exit status.
	int run(const volatile std::sig_atomic_t &stop_signal);

private:
	enum class Flow { Continue, Stop };

	int open();
	Flow serviceTimers(double now_s);
	int pollTimeoutMs(double now_s) const;
	void serviceGcs();  // bounded work (kGcsMessagesPerPoll ...); sets _gcs_pending
	Flow serviceSim(short revents);
	Flow fail(const char *format, ...) __attribute__((format(printf, 2, 3)));

	const SitlOptions &_opt;
	ftppc::StackParams &_params;
	ftppc::ControlStack _stack;
	ftppc::SurfaceFaultStage _faults;
	SimBridge _bridge;
	TcpClientLink _sim;
	UdpLink _gcs_link;
	GcsServer _gcs;
	MavlinkFramer _sim_framer;
	MavlinkFramer _gcs_framer;
	GcsSigning _signing;
	RxChunk _rx;
	RxChunk _gcs_rx;         // the GCS datagram being worked through, from _gcs_rx_pos
	size_t _gcs_rx_pos{0};
	bool _gcs_pending{false};  // GCS work left over: poll without waiting
	TxBuffer _sim_tx;

	double _connect_deadline_s{0.0};
	double _next_connect_s{0.0};
	double _next_heartbeat_s{0.0};
	double _next_attitude_s{0.0};
	double _last_sim_rx_s{0.0};
	int _exit_code{kExitOk};
};

}  // namespace ftppc_sitl
