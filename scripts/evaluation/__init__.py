"""Replay evaluation: single-window retrieval of several methods on the scan
core's windows, online metrics of the localizer's output, plots and the results table.
Entry point: scripts/evaluate.py; decisions: docs/evaluation.md."""
