// MAVLink 2 signing of the GCS link (--gcs-signing-key FILE): outgoing messages are signed
// with the key, and a message that changes something (PARAM_SET, COMMAND_LONG, COMMAND_INT)
// is taken only with a valid signature; reads (heartbeat, parameter requests, ping) may come
// unsigned, so a ground station without the key still sees the autopilot.
#pragma once

#include <cstddef>
#include <cstdint>

#include "links.hpp"
#include "sitl_mavlink.hpp"

namespace ftppc_sitl {

constexpr size_t kSigningKeyBytes = 32;

// The key file: 64 hex digits, surrounding whitespace allowed. False: `error` holds one line.
bool loadSigningKey(const char *path, uint8_t (&key)[kSigningKeyBytes], char *error, size_t error_size);

// The unsigned messages a signing link still accepts (the accept_unsigned_callback).
bool acceptUnsigned(const mavlink_status_t *status, uint32_t msgid);

class GcsSigning {
public:
	// Makes `framer` check signatures with the key. The timestamp starts at the wall clock
	// (signing's 10 us units since 2015-01-01), as the protocol asks, so a restarted autopilot
	// is not taken for a replay. GcsServer::signOutgoing signs what the GCS link sends.
	void enable(const uint8_t (&key)[kSigningKeyBytes], MavlinkFramer &framer);
	mavlink_signing_t *signing() { return &_signing; }
	mavlink_signing_streams_t *streams() { return &_streams; }

private:
	mavlink_signing_t _signing{};
	mavlink_signing_streams_t _streams{};
};

}  // namespace ftppc_sitl
