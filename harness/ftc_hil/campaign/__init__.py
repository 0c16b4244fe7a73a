"""`ftc-hil campaign`: many runs of one scenario, locally or on a Dask cluster, into one store.

campaign file (spec) -> resolved runs (axes, envelope) -> engine (warm local workers or Dask)
-> results store (one Parquet file per run) -> report.html. Every run goes through the same
runner as `ftc-hil run`, so a campaign's run gives the same log.csv as that run alone.
"""
