// What the build includes. FTPPC_BASELINES 1: the research baselines (pidftppc_literal, bsc,
// bsc_soft, cascade) and their parameters (FTC_CTRL, FTC_BSC_*, FTC_CAS_*, FTC_TRIM_*, from
// module_baselines.yaml) and the control-surface fault injection (FTC_FLT_*); 0: a flight
// build that carries pidftppc alone. PX4 sets it from the
// Kconfig option FTPPC_CONTROL_BASELINES (out of tree: the CMake option of that name); the
// host build builds both (ftppc_core and ftppc_core_flight).
#pragma once

#if !defined(FTPPC_BASELINES) || (FTPPC_BASELINES != 0 && FTPPC_BASELINES != 1)
#error "FTPPC_BASELINES must be defined as 0 or 1 by the build (Kconfig FTPPC_CONTROL_BASELINES)"
#endif
