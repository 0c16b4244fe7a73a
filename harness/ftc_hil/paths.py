"""Where the project's parts live, found from this file (no globals beyond constants)."""
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
JSBSIM_ROOT = REPO_ROOT / "jsbsim_aircraft"
BUILD_DIR = REPO_ROOT / "build"
CPP_BUILD_DIR = BUILD_DIR / "cpp"
BENCH_DIR = BUILD_DIR / "bench"
SCENARIO_DIR = REPO_ROOT / "scenarios"
