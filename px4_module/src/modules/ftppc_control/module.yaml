# Parameters of ftppc_control, in PX4's module configuration format (validation/module_schema.yaml).
# The one source of every parameter, with module_baselines.yaml (the research baselines and
# the fault injection, built only with the Kconfig option FTPPC_CONTROL_BASELINES): PX4's
# build generates its parameters from these files, and generate_params.py generates the C++
# tables and defaults (StackParams, FaultParams, the rows ftppc_sitl serves) from them at
# build time. A unit PX4's list lacks stays out of 'unit' and is
# named by a line "Unit: U (not in PX4's unit list)." of description.long. The FTC_SP_* and
# FTC_ENG_* entries (group "FTPPC PX4 Shell") belong to the PX4 shell only.

module_name: ftppc_control

parameters:
    - group: FTPPC Controller
      definitions:
        FTC_SURF_LIM:
            description:
                short: "Surface deflection limit (aileron, elevator, rudder)"
            type: float
            min: 1.0
            max: 45.0
            unit: deg
            decimal: 2
            default: 25.0
        FTC_REF_OMEGA:
            description:
                short: "Reference shaper natural frequency (critically damped)"
            type: float
            min: 0.5
            max: 50.0
            unit: rad/s
            decimal: 2
            default: 4.0
        FTC_K1:
            description:
                short: "PID-type filter k1 (double pole of s)"
            type: float
            min: 0.01
            max: 200.0
            unit: 1/s
            decimal: 2
            default: 20.0
        FTC_K2:
            description:
                short: "PID-type filter gain k2"
            type: float
            min: 0.01
            max: 200.0
            decimal: 2
            default: 11.6
        FTC_K3:
            description:
                short: "Predictor gain k3"
            type: float
            min: 0.0
            max: 200.0
            unit: 1/s
            decimal: 2
            default: 2.0
        FTC_K4:
            description:
                short: "Disturbance observer gain k4"
            type: float
            min: 0.0
            max: 200.0
            unit: 1/s
            decimal: 2
            default: 1.5
        FTC_K5:
            description:
                short: "Prediction-error weight k5 (observer and adaptive law)"
            type: float
            min: 0.0
            max: 200.0
            decimal: 2
            default: 3.2
        FTC_K6:
            description:
                short: "Adaptive law rate k6"
            type: float
            min: 0.0
            max: 1000.0
            decimal: 2
            default: 10.0
        FTC_K7:
            description:
                short: "Adaptive law sigma modification k7"
            type: float
            min: 0.0
            max: 100.0
            decimal: 2
            default: 0.4
        FTC_K8_MU:
            description:
                short: "Filtered-error decay rate k8, bank axis"
            type: float
            min: 0.01
            max: 500.0
            unit: 1/s
            decimal: 2
            default: 20.0
        FTC_K8_AL:
            description:
                short: "Filtered-error decay rate k8, angle-of-attack axis"
            type: float
            min: 0.01
            max: 500.0
            unit: 1/s
            decimal: 2
            default: 20.0
        FTC_K8_BE:
            description:
                short: "Filtered-error decay rate k8, sideslip axis"
            type: float
            min: 0.01
            max: 500.0
            unit: 1/s
            decimal: 2
            default: 20.0
        FTC_FF_EN:
            description:
                short: "Feed forward the nominal model part of F (0 off, 1 on)"
            type: boolean
            default: 0
        FTC_DOB_EN:
            description:
                short: "Disturbance observer D^ in the law (0 off: diagnosis only)"
            type: boolean
            default: 1
        FTC_NN_NODES:
            description:
                short: "RBF network nodes (centres on the input-cube diagonal)"
            type: int32
            min: 1
            max: 49
            default: 25
        FTC_NN_WIDTH:
            description:
                short: "RBF Gaussian width (scaled inputs)"
            type: float
            min: 0.05
            max: 20.0
            decimal: 2
            default: 1.0
        FTC_NN_SDOT_SC:
            description:
                short: "RBF input scale of s' (s' is divided by it)"
            type: float
            min: 0.01
            max: 1000.0
            unit: 1/s
            decimal: 2
            default: 20.0
        FTC_NN_RATE_SC:
            description:
                short: "RBF input scale of body rates"
            type: float
            min: 0.01
            max: 10.0
            unit: rad/s
            decimal: 2
            default: 0.5
        FTC_LPF_HZ:
            description:
                short: "Butterworth cutoff of u0 before the network"
            type: float
            min: 0.1
            max: 100.0
            unit: Hz
            decimal: 2
            default: 10.0
        FTC_RECOV_RATE:
            description:
                short: "Bound recovery: controller envelope shrink rate (0 off)"
            type: float
            min: 0.0
            max: 10.0
            unit: 1/s
            decimal: 2
            default: 1.0
        FTC_AW_SHARE:
            description:
                short: "Anti-windup: hold Int(s_i) above this saturated share"
            type: float
            min: 0.0
            max: 1.0
            decimal: 2
            default: 0.05
    - group: FTPPC Prescribed Performance
      definitions:
        FTC_ETA_MU:
            description:
                short: "Prescribed bound decay rate eta, bank"
            type: float
            min: 0.0
            max: 10.0
            unit: 1/s
            decimal: 2
            default: 0.2
        FTC_ETA_AL:
            description:
                short: "Prescribed bound decay rate eta, angle of attack"
            type: float
            min: 0.0
            max: 10.0
            unit: 1/s
            decimal: 2
            default: 0.2
        FTC_ETA_BE:
            description:
                short: "Prescribed bound decay rate eta, sideslip"
            type: float
            min: 0.0
            max: 10.0
            unit: 1/s
            decimal: 2
            default: 0.2
        FTC_KL_MU:
            description:
                short: "Lower bound factor kl, bank"
            type: float
            min: 0.01
            max: 10.0
            decimal: 2
            default: 0.6
        FTC_KL_AL:
            description:
                short: "Lower bound factor kl, angle of attack"
            type: float
            min: 0.01
            max: 10.0
            decimal: 2
            default: 0.6
        FTC_KL_BE:
            description:
                short: "Lower bound factor kl, sideslip"
            type: float
            min: 0.01
            max: 10.0
            decimal: 2
            default: 0.6
        FTC_KU_MU:
            description:
                short: "Upper bound factor ku, bank"
            type: float
            min: 0.01
            max: 10.0
            decimal: 2
            default: 0.6
        FTC_KU_AL:
            description:
                short: "Upper bound factor ku, angle of attack"
            type: float
            min: 0.01
            max: 10.0
            decimal: 2
            default: 0.6
        FTC_KU_BE:
            description:
                short: "Upper bound factor ku, sideslip"
            type: float
            min: 0.01
            max: 10.0
            decimal: 2
            default: 0.6
        FTC_EPS0_MU:
            description:
                short: "Prescribed performance function start eps0, bank"
            type: float
            min: 0.01
            max: 90.0
            unit: deg
            decimal: 2
            default: 1.72
        FTC_EPS0_AL:
            description:
                short: "Prescribed performance function start eps0, alpha"
            type: float
            min: 0.01
            max: 90.0
            unit: deg
            decimal: 2
            default: 4.58
        FTC_EPS0_BE:
            description:
                short: "Prescribed performance function start eps0, sideslip"
            type: float
            min: 0.01
            max: 90.0
            unit: deg
            decimal: 2
            default: 1.72
        FTC_EPSI_MU:
            description:
                short: "Prescribed performance function final epsinf, bank"
            type: float
            min: 0.01
            max: 90.0
            unit: deg
            decimal: 2
            default: 0.57
        FTC_EPSI_AL:
            description:
                short: "Prescribed performance function final epsinf, alpha"
            type: float
            min: 0.01
            max: 90.0
            unit: deg
            decimal: 2
            default: 2.29
        FTC_EPSI_BE:
            description:
                short: "Prescribed performance function final epsinf, sideslip"
            type: float
            min: 0.01
            max: 90.0
            unit: deg
            decimal: 2
            default: 0.29
        FTC_PPF_DELTA:
            description:
                short: "Transform clamp margin: v kept within (1 - delta) of bound"
            type: float
            min: 0.00001
            max: 0.5
            decimal: 2
            default: 0.01
    - group: FTPPC Airspeed Hold
      definitions:
        FTC_SPD_P:
            description:
                short: "Airspeed hold proportional gain (throttle per m/s)"
                long: |
                    Unit: 1/(m/s) (not in PX4's unit list).
            type: float
            min: 0.0
            max: 10.0
            decimal: 2
            default: 0.05
        FTC_SPD_I:
            description:
                short: "Airspeed hold integral gain"
                long: |
                    Unit: 1/m (not in PX4's unit list).
            type: float
            min: 0.0
            max: 10.0
            decimal: 2
            default: 0.02
        FTC_THR_TRIM:
            description:
                short: "Trim throttle (airspeed hold feed-forward)"
            type: float
            min: 0.0
            max: 1.0
            decimal: 3
            default: 0.334
        FTC_THR_IMAX:
            description:
                short: "Airspeed hold integrator limit (throttle)"
            type: float
            min: 0.0
            max: 1.0
            decimal: 2
            default: 0.3
    - group: FTPPC Airframe Model
      definitions:
        FTC_AF_JX:
            description:
                short: "Airframe roll inertia Jx"
            type: float
            min: 0.0001
            max: 1000.0
            unit: kg m^2
            decimal: 4
            default: 0.8244
        FTC_AF_JY:
            description:
                short: "Airframe pitch inertia Jy"
            type: float
            min: 0.0001
            max: 1000.0
            unit: kg m^2
            decimal: 3
            default: 1.135
        FTC_AF_JZ:
            description:
                short: "Airframe yaw inertia Jz"
            type: float
            min: 0.0001
            max: 1000.0
            unit: kg m^2
            decimal: 3
            default: 1.759
        FTC_AF_JXZ:
            description:
                short: "Airframe product of inertia Jxz (integral of xz dm)"
            type: float
            min: -1000.0
            max: 1000.0
            unit: kg m^2
            decimal: 4
            default: 0.1204
        FTC_AF_S:
            description:
                short: "Wing area"
            type: float
            min: 0.001
            max: 100.0
            unit: m^2
            decimal: 2
            default: 0.55
        FTC_AF_B:
            description:
                short: "Wing span"
            type: float
            min: 0.01
            max: 100.0
            unit: m
            decimal: 4
            default: 2.8956
        FTC_AF_C:
            description:
                short: "Mean aerodynamic chord"
            type: float
            min: 0.001
            max: 20.0
            unit: m
            decimal: 5
            default: 0.18994
        FTC_AF_CLL0:
            description:
                short: "Rolling moment coefficient Cl0"
            type: float
            min: -10.0
            max: 10.0
            decimal: 2
            default: 0.0
        FTC_AF_CLLB:
            description:
                short: "Rolling moment derivative Cl_beta"
                long: |
                    Unit: 1/rad (not in PX4's unit list).
            type: float
            min: -10.0
            max: 10.0
            decimal: 2
            default: -0.12
        FTC_AF_CLLP:
            description:
                short: "Roll damping Cl_p (p by b/2V)"
            type: float
            min: -10.0
            max: 10.0
            decimal: 2
            default: -0.26
        FTC_AF_CLLR:
            description:
                short: "Rolling moment Cl_r (r by b/2V)"
            type: float
            min: -10.0
            max: 10.0
            decimal: 2
            default: 0.14
        FTC_AF_CLLDA:
            description:
                short: "Rolling moment per aileron Cl_da"
                long: |
                    Unit: 1/rad (not in PX4's unit list).
            type: float
            min: -10.0
            max: 10.0
            decimal: 2
            default: 0.08
        FTC_AF_CLLDR:
            description:
                short: "Rolling moment per rudder Cl_dr"
                long: |
                    Unit: 1/rad (not in PX4's unit list).
            type: float
            min: -10.0
            max: 10.0
            decimal: 3
            default: 0.105
        FTC_AF_CM0:
            description:
                short: "Pitching moment coefficient Cm0"
            type: float
            min: -10.0
            max: 10.0
            decimal: 5
            default: -0.02338
        FTC_AF_CMA:
            description:
                short: "Pitching moment derivative Cm_alpha"
                long: |
                    Unit: 1/rad (not in PX4's unit list).
            type: float
            min: -10.0
            max: 10.0
            decimal: 2
            default: -0.38
        FTC_AF_CMQ:
            description:
                short: "Pitch damping Cm_q (q by c/2V)"
            type: float
            min: -100.0
            max: 100.0
            decimal: 2
            default: -3.6
        FTC_AF_CMDE:
            description:
                short: "Pitching moment per elevator Cm_de"
                long: |
                    Unit: 1/rad (not in PX4's unit list).
            type: float
            min: -10.0
            max: 10.0
            decimal: 2
            default: -0.5
        FTC_AF_CN0:
            description:
                short: "Yawing moment coefficient Cn0"
            type: float
            min: -10.0
            max: 10.0
            decimal: 2
            default: 0.0
        FTC_AF_CNB:
            description:
                short: "Yawing moment derivative Cn_beta"
                long: |
                    Unit: 1/rad (not in PX4's unit list).
            type: float
            min: -10.0
            max: 10.0
            decimal: 2
            default: 0.25
        FTC_AF_CNP:
            description:
                short: "Yawing moment Cn_p (p by b/2V)"
            type: float
            min: -10.0
            max: 10.0
            decimal: 3
            default: 0.022
        FTC_AF_CNR:
            description:
                short: "Yaw damping Cn_r (r by b/2V)"
            type: float
            min: -10.0
            max: 10.0
            decimal: 2
            default: -0.35
        FTC_AF_CNDA:
            description:
                short: "Yawing moment per aileron Cn_da"
                long: |
                    Unit: 1/rad (not in PX4's unit list).
            type: float
            min: -10.0
            max: 10.0
            decimal: 2
            default: 0.06
        FTC_AF_CNDR:
            description:
                short: "Yawing moment per rudder Cn_dr"
                long: |
                    Unit: 1/rad (not in PX4's unit list).
            type: float
            min: -10.0
            max: 10.0
            decimal: 3
            default: -0.032
    - group: FTPPC PX4 Shell
      definitions:
        FTC_ENG_VMIN:
            description:
                short: "Airspeed above which the core engages in attitude-controlled modes"
                long: |
                    Below it (on the ground, during the take-off run) the shell publishes neutral
                    surfaces and PX4's throttle; the wind-axes angles are not defined at low airspeed.
            type: float
            min: 0.0
            max: 100.0
            unit: m/s
            decimal: 2
            default: 10.0
        FTC_ENG_VERR:
            description:
                short: "Max gap between ground velocity - wind and the airspeed sensor"
                long: |
                    The core's angles come from ground velocity minus the wind estimate; while
                    that speed and the airspeed sensor disagree by more than this (wind
                    estimate still converging), the core does not engage.
            type: float
            min: 0.5
            max: 50.0
            unit: m/s
            decimal: 2
            default: 4.0
        FTC_SP_MU_MAX:
            description:
                short: "Bank reference limit (from vehicle_attitude_setpoint)"
            type: float
            min: 0.0
            max: 80.0
            unit: deg
            decimal: 2
            default: 45.0
        FTC_SP_AL_MIN:
            description:
                short: "Angle-of-attack reference lower limit"
            type: float
            min: -20.0
            max: 20.0
            unit: deg
            decimal: 2
            default: -5.0
        FTC_SP_AL_MAX:
            description:
                short: "Angle-of-attack reference upper limit (stall margin)"
            type: float
            min: -20.0
            max: 30.0
            unit: deg
            decimal: 2
            default: 12.0
