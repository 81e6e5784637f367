#!/usr/bin/env python3
"""Parses a JUnit XML file with xml.etree (a real XML parser) and checks its counts.

usage: check_junit.py FILE SUITES TESTS FAILURES ERRORS
Checks the root's and every suite's tests/failures/errors attributes against the <testcase>,
<failure> and <error> elements actually present, and the totals against the arguments. Prints
what it found; exit 0 if all agree, 1 otherwise.
"""
import sys
import xml.etree.ElementTree as ET


def main():
    path, suites, tests, failures, errors = sys.argv[1], *map(int, sys.argv[2:6])
    root = ET.parse(path).getroot()
    ok = True
    if root.tag != "testsuites":
        print(f"root is <{root.tag}>, expected <testsuites>")
        return 1
    found = root.findall("testsuite")
    cases = [c for s in found for c in s.findall("testcase")]
    n_fail = sum(len(c.findall("failure")) for c in cases)
    n_err = sum(len(c.findall("error")) for c in cases)
    print(f"suites {len(found)} tests {len(cases)} failures {n_fail} errors {n_err}")
    for s in found:
        sc = s.findall("testcase")
        counted = (len(sc), sum(len(c.findall("failure")) for c in sc),
                   sum(len(c.findall("error")) for c in sc))
        attrs = (int(s.get("tests")), int(s.get("failures")), int(s.get("errors")))
        if counted != attrs:
            print(f"suite {s.get('name')}: attributes {attrs} but elements {counted}")
            ok = False
        for c in sc:
            for f in c.findall("failure") + c.findall("error"):
                msg = f.get("message", "")
                print(f"  {s.get('name')} / {c.get('name')}: {msg}")
                if "expected" not in msg or "got" not in (f.text or ""):
                    print("    failure message lacks expected/got")
                    ok = False
    totals = (int(root.get("tests")), int(root.get("failures")), int(root.get("errors")))
    if totals != (len(cases), n_fail, n_err):
        print(f"root attributes {totals} but elements {(len(cases), n_fail, n_err)}")
        ok = False
    if (len(found), len(cases), n_fail, n_err) != (suites, tests, failures, errors):
        print(f"expected suites {suites} tests {tests} failures {failures} errors {errors}")
        ok = False
    return 0 if ok else 1


sys.exit(main())
