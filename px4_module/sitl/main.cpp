// ftppc_sitl: the ftppc core as a host MAVLink autopilot, in place of PX4 SITL.
// One thread, one poll() loop over the simulator's TCP socket and the GCS UDP socket;
// every wait is bounded (connect timeout, link timeout), so a lost simulator ends the
// process with a clear line and exit status 3 instead of a hang.
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <poll.h>

#include "control_stack.hpp"
#include "gcs_server.hpp"
#include "links.hpp"
#include "sim_bridge.hpp"
#include "sitl_options.hpp"
#include "sitl_params.hpp"
#include "stack_params.hpp"

namespace {

using namespace ftppc_sitl;

constexpr int kExitOk = 0;
constexpr int kExitBadArguments = 2;
constexpr int kExitLinkFailure = 3;
constexpr double kHeartbeatPeriod_s = 1.0;
constexpr double kAttitudePeriod_s = 0.2;
constexpr double kConnectRetry_s = 0.1;

volatile std::sig_atomic_t g_stop_signal = 0;  // set by SIGTERM/SIGINT only

void onStopSignal(int sig) { g_stop_signal = sig; }

double monotonicSeconds()
{
	timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

int failLink(const char *what)
{
	std::fprintf(stderr, "ftppc_sitl: %s\n", what);
	return kExitLinkFailure;
}

void printJsonString(const char *s)
{
	std::putchar('"');
	for (; *s != '\0'; ++s) {
		if (*s == '"' || *s == '\\') {
			std::putchar('\\');
		}
		std::putchar(*s);
	}
	std::putchar('"');
}

void listParams(const ParamTable &table, ListFormat format)
{
	if (format == ListFormat::Tsv) {
		std::printf("name\ttype\tdefault\tmin\tmax\tunit\tdescription\n");
	} else {
		std::printf("[\n");
	}
	for (size_t i = 0; i < table.count(); ++i) {
		const ftppc::ParamInfo &p = table.info(i);
		const char *type = p.type == ftppc::ParamType::Int32 ? "int32" : "float";
		if (format == ListFormat::Tsv) {
			std::printf("%s\t%s\t%.7g\t%.7g\t%.7g\t%s\t%s\n", p.name, type, static_cast<double>(p.default_value),
				    static_cast<double>(p.min_value), static_cast<double>(p.max_value), p.unit, p.description);
		} else {
			std::printf("  {\"name\": ");
			printJsonString(p.name);
			std::printf(", \"type\": \"%s\", \"default\": %.7g, \"min\": %.7g, \"max\": %.7g, \"unit\": ", type,
				    static_cast<double>(p.default_value), static_cast<double>(p.min_value),
				    static_cast<double>(p.max_value));
			printJsonString(p.unit);
			std::printf(", \"description\": ");
			printJsonString(p.description);
			std::printf("}%s\n", i + 1 < table.count() ? "," : "");
		}
	}
	if (format == ListFormat::Json) {
		std::printf("]\n");
	}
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

void installSignalHandlers()
{
	struct sigaction sa {};
	sa.sa_handler = onStopSignal;
	sigemptyset(&sa.sa_mask);
	sa.sa_flags = 0;  // no SA_RESTART: poll() returns EINTR and the loop sees the flag
	sigaction(SIGTERM, &sa, nullptr);
	sigaction(SIGINT, &sa, nullptr);
	std::signal(SIGPIPE, SIG_IGN);
}

// Main loop state, kept off the stack frame of main() for readability.
struct Runtime {
	TcpClientLink sim;
	UdpLink gcs;
	MavlinkFramer sim_framer;
	MavlinkFramer gcs_framer;
	RxChunk rx;
	TxBuffer sim_tx;
};

int run(const SitlOptions &opt, ParamTable &table, ftppc::StackParams &params)
{
	static Runtime rt;  // large buffers: static storage, not the stack
	ftppc::ControlStack stack;
	stack.setParams(params);
	ftppc::SurfaceFaultStage faults;
	SimBridge bridge(stack, faults);
	GcsServer gcs(rt.gcs, table, params, stack, faults);

	if (!rt.sim.resolve(opt.sim_host, opt.sim_port)) {
		std::fprintf(stderr, "ftppc_sitl: --sim-host: cannot resolve '%s'\n", opt.sim_host);
		return kExitBadArguments;
	}
	if (!rt.gcs.open(opt.gcs_local_port, opt.gcs_remote_host, opt.gcs_remote_port)) {
		char line[200];
		std::snprintf(line, sizeof(line), "GCS link: %s", rt.gcs.lastError());
		return failLink(line);
	}
	std::fprintf(stderr, "ftppc_sitl: controller %s, simulator tcp %s:%u, GCS udp %u -> %s:%u\n",
		     ftppc::controllerName(static_cast<ftppc::ControllerType>(params.controller)), opt.sim_host,
		     opt.sim_port, opt.gcs_local_port, opt.gcs_remote_host, opt.gcs_remote_port);

	const double start_s = monotonicSeconds();
	const double connect_deadline_s = start_s + static_cast<double>(opt.connect_timeout_s);
	double next_connect_s = start_s;
	double next_heartbeat_s = start_s;
	double next_attitude_s = start_s;
	double last_sim_rx_s = start_s;
	const int send_timeout_ms = static_cast<int>(opt.link_timeout_s * 1000.f);

	while (g_stop_signal == 0) {
		double now_s = monotonicSeconds();
		if (!rt.sim.connected()) {
			if (now_s >= connect_deadline_s) {
				char line[300];
				std::snprintf(line, sizeof(line), "no simulator at tcp %s:%u within %g s (%s)", opt.sim_host,
					      opt.sim_port, static_cast<double>(opt.connect_timeout_s),
					      rt.sim.lastError()[0] ? rt.sim.lastError() : "no answer");
				return failLink(line);
			}
			if (rt.sim.fd() < 0 && now_s >= next_connect_s) {
				next_connect_s = now_s + kConnectRetry_s;
				if (rt.sim.startConnect() == ConnectStart::Connected) {
					last_sim_rx_s = now_s;
				}
			}
		} else if (now_s - last_sim_rx_s > static_cast<double>(opt.link_timeout_s)) {
			char line[200];
			std::snprintf(line, sizeof(line), "simulator link silent for more than %g s after %llu steps",
				      static_cast<double>(opt.link_timeout_s), static_cast<unsigned long long>(bridge.steps()));
			return failLink(line);
		}
		if (now_s >= next_heartbeat_s) {
			gcs.sendHeartbeat();
			next_heartbeat_s += kHeartbeatPeriod_s;
			if (next_heartbeat_s < now_s) {
				next_heartbeat_s = now_s + kHeartbeatPeriod_s;
			}
		}
		if (now_s >= next_attitude_s) {
			if (bridge.steps() > 0) {
				gcs.sendAttitude(bridge.state(), static_cast<uint32_t>(bridge.lastSensorTimeUsec() / 1000u));
			}
			next_attitude_s = now_s + kAttitudePeriod_s;
		}

		// Sleep until a socket is ready or the next timer is due; never spin.
		double wake_s = next_heartbeat_s < next_attitude_s ? next_heartbeat_s : next_attitude_s;
		if (!rt.sim.connected()) {
			wake_s = wake_s < connect_deadline_s ? wake_s : connect_deadline_s;
			if (rt.sim.fd() < 0) {
				wake_s = wake_s < next_connect_s ? wake_s : next_connect_s;
			}
		} else {
			const double silent_deadline_s = last_sim_rx_s + static_cast<double>(opt.link_timeout_s) + 1e-3;
			wake_s = wake_s < silent_deadline_s ? wake_s : silent_deadline_s;
		}
		pollfd fds[2] = {{rt.gcs.fd(), POLLIN, 0}, {rt.sim.fd(), rt.sim.pollEvents(), 0}};
		const nfds_t nfds = rt.sim.fd() >= 0 ? 2 : 1;
		const double wait_s = wake_s - now_s;
		const int timeout_ms = wait_s <= 0.0 ? 0 : static_cast<int>(wait_s * 1000.0) + 1;
		const int ready = poll(fds, nfds, timeout_ms);
		if (ready < 0) {
			if (errno == EINTR) {
				continue;
			}
			return failLink("poll failed");
		}
		if (ready == 0) {
			continue;
		}

		if (fds[0].revents & POLLIN) {
			while (rt.gcs.receive(rt.rx)) {
				for (size_t i = 0; i < rt.rx.size; ++i) {
					if (rt.gcs_framer.feed(rt.rx.bytes[i])) {
						gcs.onMessage(rt.gcs_framer.message());
					}
				}
			}
		}
		if (nfds == 2 && fds[1].revents != 0) {
			const LinkEvent ev = rt.sim.service(fds[1].revents, rt.rx);
			now_s = monotonicSeconds();
			if (ev == LinkEvent::Connected) {
				last_sim_rx_s = now_s;
				std::fprintf(stderr, "ftppc_sitl: connected to the simulator\n");
			} else if (ev == LinkEvent::Error && !rt.sim.connected()) {
				// connect refused or failed: retry until the connect deadline
			} else if (ev == LinkEvent::Closed || ev == LinkEvent::Error) {
				char line[240];
				std::snprintf(line, sizeof(line), "simulator link lost after %llu steps: %s",
					      static_cast<unsigned long long>(bridge.steps()), rt.sim.lastError());
				return failLink(line);
			} else if (ev == LinkEvent::Data) {
				last_sim_rx_s = now_s;
				for (size_t i = 0; i < rt.rx.size; ++i) {
					if (!rt.sim_framer.feed(rt.rx.bytes[i])) {
						continue;
					}
					if (bridge.onMessage(rt.sim_framer.message(), rt.sim_tx) == StepResult::ProtocolError) {
						return failLink(bridge.lastError());
					}
				}
				if (rt.sim_tx.size() > 0 && !rt.sim.sendAll(rt.sim_tx, send_timeout_ms)) {
					char line[240];
					std::snprintf(line, sizeof(line), "simulator link lost after %llu steps: %s",
						      static_cast<unsigned long long>(bridge.steps()), rt.sim.lastError());
					return failLink(line);
				}
			}
		}
	}
	std::fprintf(stderr, "ftppc_sitl: stopped by signal %d after %llu steps\n", static_cast<int>(g_stop_signal),
		     static_cast<unsigned long long>(bridge.steps()));
	return kExitOk;
}

}  // namespace

int main(int argc, char **argv)
{
	SitlOptions opt;
	char error[256];
	if (!parseOptions(argc, argv, opt, error, sizeof(error))) {
		std::fprintf(stderr, "ftppc_sitl: %s\n", error);
		return kExitBadArguments;
	}
	if (opt.help) {
		std::fputs(kUsage, stdout);
		return kExitOk;
	}
	static ftppc::StackParams params;  // defaults: the paper's values
	ParamTable table(params);
	if (opt.list_params != ListFormat::None) {
		listParams(table, opt.list_params);
		return kExitOk;
	}
	if (!applyArguments(opt, table, params)) {
		return kExitBadArguments;
	}
	installSignalHandlers();
	return run(opt, table, params);
}
