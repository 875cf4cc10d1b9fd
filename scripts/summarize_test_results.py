#!/usr/bin/python3
"""Counts test cases in the JUnit XML that gtest, rostest and pytest leave under a folder.

A rostest leaves two files per .test: the wrapper (rostest-*.xml, one case per <test>)
and the inner gtest's own (rosunit-<test-name>.xml). The inner file is counted when it
exists; the wrapper only when the inner one is missing (the test binary crashed or never
started). catkin writes MISSING-*.xml when a test produced no result: always a failure.
Prints the failures by name and a last line "N passed, N failed"; exits 1 on a failure.
"""
import pathlib
import sys
import xml.etree.ElementTree as ET


def cases(path):
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as err:
        return [(f"{path.name} (unreadable result file: {err})", "failed")]
    out = []
    for case in root.iter("testcase"):
        name = f"{case.get('classname', '')}.{case.get('name', '')}"
        if case.find("failure") is not None or case.find("error") is not None:
            out.append((name, "failed"))
        elif case.find("skipped") is not None or case.get("status") == "notrun":
            out.append((name, "skipped"))
        else:
            out.append((name, "passed"))
    if not out and int(root.get("failures", 0)) + int(root.get("errors", 0)) > 0:
        out.append((path.name, "failed"))
    return out


def main():
    folder = pathlib.Path(sys.argv[1])
    line_only = "--line-only" in sys.argv
    files = sorted(folder.rglob("*.xml"))
    inner = {f.name[len("rosunit-"):-len(".xml")] for f in files if f.name.startswith("rosunit-")}
    results = []
    for f in files:
        if f.name.startswith("rostest-"):
            for name, state in cases(f):
                test_name = name.rsplit(".test", 1)[-1] if ".test" in name else name
                if test_name not in inner:
                    results.append((f"{f.name}: {name}", state))
        elif f.name.startswith("MISSING-"):
            results.append((f.name, "failed"))
        else:
            results.extend(cases(f))
    passed = sum(1 for _, s in results if s == "passed")
    failed = [n for n, s in results if s == "failed"]
    skipped = sum(1 for _, s in results if s == "skipped")
    if not line_only:
        for name in failed:
            print(f"FAILED: {name}")
        if skipped:
            print(f"({skipped} skipped)")
    print(f"{passed} passed, {len(failed)} failed")
    return 1 if failed or not results else 0


if __name__ == "__main__":
    sys.exit(main())
