#!/usr/bin/python3
"""A perturbed copy of a survey bag for known-answer checks: noise, a sample shift, dropped
first traces (edenet_localization.evaluation.perturb; usage: --help)."""
import sys

from edenet_localization.evaluation.perturb import main

if __name__ == "__main__":
    sys.exit(main())
