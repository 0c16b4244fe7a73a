"""ftc_hil: JSBSim plant, MAVLink lockstep link, scenarios and judge for the PIDFTPPC controller."""
import os

# The harness's linear algebra is small (the trim's few-by-few solves, the judge's arrays): one
# thread does it at once. OpenBLAS's worker threads would spin after every call on a CPU that the
# lockstep loop, or another campaign worker, needs. Set before anything imports numpy; a value
# the user set stays.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
