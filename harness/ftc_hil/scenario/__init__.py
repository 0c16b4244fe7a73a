"""The scenario file: its dataclasses, loading and checking."""
