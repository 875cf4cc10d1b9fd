"""The README's results table is the one scripts/readme_table.py makes from the
committed docs/results/*/results.json: no number in it is typed by hand or left stale."""
import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from edenet_localization.evaluation import readme_table


def test_readme_table_is_made_from_the_committed_results():
    table = readme_table.build()
    with open(os.path.join(ROOT, "README.md")) as f:
        readme = f.read()
    assert table in readme, "README results table differs from scripts/readme_table.py:\n" + table
    assert table.count("\n") >= 6 and "EDENet" in table
