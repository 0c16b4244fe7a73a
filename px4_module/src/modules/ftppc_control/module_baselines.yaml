# The research part of ftppc_control's parameters, in PX4's module configuration format: the
# controller selection among the paper's baselines (FTC_CTRL), the backstepping (FTC_BSC_*)
# and cascade (FTC_CAS_*, FTC_TRIM_*) baselines, and the control-surface fault injection
# (FTC_FLT_*). Built only with the Kconfig option FTPPC_CONTROL_BASELINES (the CMake option
# FTPPC_BASELINES on the host); a flight build carries module.yaml alone and flies pidftppc.
# Same conventions as module.yaml, which generate_params.py reads first.

module_name: ftppc_control

parameters:
    - group: FTPPC Controller
      definitions:
        FTC_CTRL:
            description:
                short: "Controller: 0 pidftppc 1 literal 2 bsc 3 bsc_soft 4 cascade"
            type: enum
            values:
                0: pidftppc
                1: pidftppc_literal
                2: bsc
                3: bsc_soft
                4: cascade
            default: 0
    - group: FTPPC Backstepping
      definitions:
        FTC_BSC_K1:
            description:
                short: "Backstepping attitude gain K1"
            type: float
            min: 0.01
            max: 500.0
            unit: 1/s
            decimal: 2
            default: 20.0
        FTC_BSC_K2:
            description:
                short: "Backstepping rate gain K2"
            type: float
            min: 0.01
            max: 500.0
            unit: 1/s
            decimal: 2
            default: 20.0
        FTC_BSC_SOFT_K:
            description:
                short: "Backstepping gains K1 = K2 of the bsc_soft controller"
            type: float
            min: 0.01
            max: 500.0
            unit: 1/s
            decimal: 2
            default: 5.0
        FTC_BSC_TAU:
            description:
                short: "Backstepping filter time constant for x2c'"
            type: float
            min: 0.001
            max: 1.0
            unit: s
            decimal: 2
            default: 0.02
    - group: FTPPC Cascade
      definitions:
        FTC_CAS_TC_MU:
            description:
                short: "Cascade attitude time constant, bank"
            type: float
            min: 0.01
            max: 10.0
            unit: s
            decimal: 2
            default: 0.25
        FTC_CAS_TC_AL:
            description:
                short: "Cascade attitude time constant, angle of attack"
            type: float
            min: 0.01
            max: 10.0
            unit: s
            decimal: 2
            default: 0.25
        FTC_CAS_TC_BE:
            description:
                short: "Cascade attitude time constant, sideslip"
            type: float
            min: 0.01
            max: 10.0
            unit: s
            decimal: 2
            default: 0.25
        FTC_CAS_P_P:
            description:
                short: "Cascade roll-rate proportional gain"
            type: float
            min: 0.0
            max: 500.0
            unit: 1/s
            decimal: 2
            default: 15.0
        FTC_CAS_Q_P:
            description:
                short: "Cascade pitch-rate proportional gain"
            type: float
            min: 0.0
            max: 500.0
            unit: 1/s
            decimal: 2
            default: 15.0
        FTC_CAS_R_P:
            description:
                short: "Cascade yaw-rate proportional gain"
            type: float
            min: 0.0
            max: 500.0
            unit: 1/s
            decimal: 2
            default: 15.0
        FTC_CAS_P_I:
            description:
                short: "Cascade roll-rate integral gain"
                long: |
                    Unit: 1/s^2 (not in PX4's unit list).
            type: float
            min: 0.0
            max: 500.0
            decimal: 2
            default: 10.0
        FTC_CAS_Q_I:
            description:
                short: "Cascade pitch-rate integral gain"
                long: |
                    Unit: 1/s^2 (not in PX4's unit list).
            type: float
            min: 0.0
            max: 500.0
            decimal: 2
            default: 10.0
        FTC_CAS_R_I:
            description:
                short: "Cascade yaw-rate integral gain"
                long: |
                    Unit: 1/s^2 (not in PX4's unit list).
            type: float
            min: 0.0
            max: 500.0
            decimal: 2
            default: 10.0
        FTC_CAS_P_FF:
            description:
                short: "Cascade roll-rate feed-forward"
            type: float
            min: 0.0
            max: 500.0
            unit: 1/s
            decimal: 2
            default: 11.5
        FTC_CAS_Q_FF:
            description:
                short: "Cascade pitch-rate feed-forward"
            type: float
            min: 0.0
            max: 500.0
            unit: 1/s
            decimal: 2
            default: 0.5
        FTC_CAS_R_FF:
            description:
                short: "Cascade yaw-rate feed-forward"
            type: float
            min: 0.0
            max: 500.0
            unit: 1/s
            decimal: 2
            default: 6.9
        FTC_CAS_IMAX:
            description:
                short: "Cascade rate integrator limit"
            type: float
            min: 0.0
            max: 1000.0
            unit: rad/s^2
            decimal: 2
            default: 20.0
        FTC_CAS_RMAX:
            description:
                short: "Cascade body-rate set-point limit"
            type: float
            min: 0.01
            max: 10.0
            unit: rad/s
            decimal: 2
            default: 1.5
        FTC_CAS_VTRIM:
            description:
                short: "Cascade trim airspeed for scaling and allocation"
            type: float
            min: 1.0
            max: 100.0
            unit: m/s
            decimal: 2
            default: 25.0
        FTC_TRIM_A:
            description:
                short: "Aileron trim (cascade)"
            type: float
            min: -45.0
            max: 45.0
            unit: deg
            decimal: 2
            default: 0.0
        FTC_TRIM_E:
            description:
                short: "Elevator trim (cascade)"
            type: float
            min: -45.0
            max: 45.0
            unit: deg
            decimal: 3
            default: -6.752
        FTC_TRIM_R:
            description:
                short: "Rudder trim (cascade)"
            type: float
            min: -45.0
            max: 45.0
            unit: deg
            decimal: 2
            default: 0.0
    - group: FTPPC Fault Injection
      definitions:
        FTC_FLT_A_EFF:
            description:
                short: "Injected WRONG fault: aileron effectiveness"
            type: float
            min: 0.0
            max: 1.0
            decimal: 2
            default: 0.5
        FTC_FLT_A_BIAS:
            description:
                short: "Injected WRONG fault: aileron bias"
            type: float
            min: -45.0
            max: 45.0
            unit: deg
            decimal: 2
            default: 2.0
        FTC_FLT_E_EFF:
            description:
                short: "Injected WRONG fault: elevator effectiveness"
            type: float
            min: 0.0
            max: 1.0
            decimal: 2
            default: 0.5
        FTC_FLT_E_BIAS:
            description:
                short: "Injected WRONG fault: elevator bias"
            type: float
            min: -45.0
            max: 45.0
            unit: deg
            decimal: 2
            default: 2.0
        FTC_FLT_R_EFF:
            description:
                short: "Injected WRONG fault: rudder effectiveness"
            type: float
            min: 0.0
            max: 1.0
            decimal: 2
            default: 0.5
        FTC_FLT_R_BIAS:
            description:
                short: "Injected WRONG fault: rudder bias"
            type: float
            min: -45.0
            max: 45.0
            unit: deg
            decimal: 2
            default: 2.0
