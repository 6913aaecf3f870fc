"""Checked-in output of `drlspec generate specs/*.yaml` (kept in step by a golden test)."""
