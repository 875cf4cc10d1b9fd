#!/usr/bin/python3
"""Replay evaluation: retrieval recall of several methods and the online localizer's
numbers on a suite or on own bags (edenet_localization.evaluation.harness; usage: --help)."""
import sys

from edenet_localization.evaluation.harness import main

if __name__ == "__main__":
    try:
        sys.exit(main())
    except (RuntimeError, ValueError, OSError) as e:  # a tool's or an input's fault: one message
        sys.stderr.write(f"\nevaluate: {e}\n")
        sys.exit(1)
