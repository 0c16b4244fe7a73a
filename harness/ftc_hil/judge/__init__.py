"""The judge: prescribed bounds and verdicts from the plant's truth."""
