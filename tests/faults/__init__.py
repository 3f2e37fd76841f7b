"""Fault injection: the compass log under SIGKILL (issue 8)."""
