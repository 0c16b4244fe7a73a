"""The harness's MAVSDK side against the real ftppc_sitl: params by type, injection refused until enabled."""
from __future__ import annotations

import socket
from pathlib import Path

import pytest
from test_hil_support import build_dir

from ftc_hil.autopilot.process import AutopilotProcess, find_binary, free_udp_port
from ftc_hil.link.gcs import Gcs, GcsConfig, GcsError, UnknownParamError
from ftc_hil.scenario.spec import Fault


@pytest.fixture()
def gcs(cpp_build_dir: Path):
    with socket.socket() as s:          # a sim port nobody listens on: the GCS side works without it
        s.bind(("127.0.0.1", 0))
        sim_port = s.getsockname()[1]
    port = free_udp_port()
    g = Gcs(GcsConfig(f"udpin://127.0.0.1:{port}", connect_timeout_s=10.0))
    ap = AutopilotProcess(find_binary(build_dir(cpp_build_dir)), sim_port, port,
                          connect_timeout_s=30.0, link_timeout_s=5.0)
    ap.start()
    try:
        g.wait_autopilot()
        yield g
    finally:
        g.close()
        ap.stop()
        assert not ap.alive()


def test_params_by_type_and_unknown_names(gcs: Gcs) -> None:
    gcs.set_param("FTC_CTRL", 2.0)                  # an Int32 parameter, sent as an integer
    assert gcs.get_param("FTC_CTRL") == 2.0
    gcs.set_param("FTC_K1", 15.5)
    assert gcs.get_param("FTC_K1") == pytest.approx(15.5)
    with pytest.raises(UnknownParamError):
        gcs.set_param("FTC_NOPE", 1.0)


def test_injection_refused_until_sys_failure_en(gcs: Gcs) -> None:
    fault = Fault(time_s=1.0, surface="elevator", type="wrong", effectiveness=0.3, bias_deg=-1.5)
    gcs.set_param("SYS_FAILURE_EN", 0.0)
    with pytest.raises(GcsError, match=r"DENIED|denied|refused"):
        gcs.inject(fault)
    gcs.set_param("SYS_FAILURE_EN", 1.0)
    gcs.inject(fault)                               # accepted: returns after the COMMAND_ACK
    assert gcs.get_param("FTC_FLT_E_EFF") == pytest.approx(0.3)
    assert gcs.get_param("FTC_FLT_E_BIAS") == pytest.approx(-1.5)
    gcs.inject(Fault(time_s=2.0, surface="rudder", type="stuck"))
    gcs.inject(Fault(time_s=3.0, surface="rudder", type="ok"))
