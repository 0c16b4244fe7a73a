// Command line of ftppc_sitl. Parsing is pure (no I/O) so that a test can drive it.
#pragma once

#include <cstdint>

namespace ftppc_sitl {

enum class ListFormat { None, Tsv, Json };

struct SitlOptions {
	const char *sim_host{"127.0.0.1"};
	uint16_t sim_port{4560};           // PX4 SITL's simulator port
	uint16_t gcs_local_port{14580};    // PX4 SITL instance 0 binds this ...
	uint16_t gcs_remote_port{14540};   // ... and sends to the API/offboard port
	const char *gcs_remote_host{"127.0.0.1"};
	// The GCS socket's own address: loopback unless a ground station on another host needs it.
	const char *gcs_host{"127.0.0.1"};
	const char *gcs_signing_key{nullptr};  // file with the MAVLink 2 signing key (64 hex digits)
	const char *controller{nullptr};   // a name controllerFromName() knows
	static constexpr int kMaxParams = 256;
	const char *param_args[kMaxParams]{};  // "NAME=VALUE", checked against the table later
	int param_count{0};
	float connect_timeout_s{30.f};
	float link_timeout_s{10.f};
	ListFormat list_params{ListFormat::None};
	bool help{false};
};

// Returns true on success; otherwise error holds one line (no trailing newline).
bool parseOptions(int argc, char **argv, SitlOptions &out, char *error, int error_size);

extern const char kUsage[];

}  // namespace ftppc_sitl
