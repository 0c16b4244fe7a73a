"""Reports from judged runs: JUnit, figures, the controller comparison."""
