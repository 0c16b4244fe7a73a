# State of the fault-tolerant prescribed-performance attitude controller (ftppc_control),
# one sample per controller step, for the log: what the paper's figures plot.
# Angles are wind-axes bank about the velocity vector, angle of attack, sideslip (mu, alpha, beta).

uint64 timestamp                # [us] Time since system start
uint64 timestamp_sample         # [us] vehicle_angular_velocity sample this step ran on

uint8 controller                # FTC_CTRL: 0 pidftppc, 1 literal, 2 bsc, 3 bsc_soft, 4 cascade
bool engaged                    # core is flying the vehicle (else standby or manual pass-through)
float32 time_s                  # [s] time since engagement (the prescribed bounds' clock)

float32[3] x1                   # [rad] measured mu, alpha, beta
float32[3] x1_ref               # [rad] shaped reference
float32[3] error                # [rad] x1 - x1_ref
float32[3] bound_lower          # [rad] -kl eps(t)
float32[3] bound_upper          # [rad] ku eps(t)
bool[3] bound_reached           # transform clamp active this step (the error met its bound)

float32[3] s                    # transformed error (pidftppc; 0 for controllers without it)
float32[3] e                    # PID-type filtered error
float32[3] d_hat                # disturbance-observer output
float32[3] nn_out               # RBF network output
float32 w_norm                  # Frobenius norm of the RBF weights

float32[3] surfaces_cmd         # [rad] aileron, elevator, rudder commanded (after saturation)
float32[3] surfaces_applied     # [rad] after the injected fault stage
bool[3] saturated               # commanded surface at its limit
uint8[3] fault_type             # injected fault per surface: MAVLink FAILURE_TYPE (0 ok, 1 off, 2 stuck, 4 wrong)
