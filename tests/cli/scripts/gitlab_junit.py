#!/usr/bin/env python3
"""Reads a JUnit report as GitLab's parser does and prints what GitLab would show.

GitLab (lib/gitlab/ci/parsers/test/junit.rb, "Unit test reports" in its docs) takes a
<testsuites> or a <testsuite> root, every <testcase> of every (nested) <testsuite>, and
gives each one a status: "failed" when it has a <failure>, "error" when it has an <error>,
"skipped" when it has a <skipped>, else "success"; its execution time is the `time`
attribute as a float (a testcase whose time does not parse fails the whole report), its
name and classname the attributes (a testcase without a name is refused). Stdlib only.

Usage: gitlab_junit.py REPORT.xml -> "success N failed N error N skipped N timed N"
(timed: testcases with a time above 0); exit 1 when GitLab would reject the report.
"""
import sys
import xml.etree.ElementTree as ET


def testcases(suite):
    for child in suite:
        if child.tag == "testcase":
            yield child
        elif child.tag == "testsuite":
            yield from testcases(child)


def main(path):
    root = ET.parse(path).getroot()
    if root.tag == "testsuites":
        suites = [s for s in root if s.tag == "testsuite"]
    elif root.tag == "testsuite":
        suites = [root]
    else:
        print(f"{path}: root <{root.tag}> is neither <testsuites> nor <testsuite>")
        return 1
    counts = {"success": 0, "failed": 0, "error": 0, "skipped": 0}
    timed = 0
    for suite in suites:
        for case in testcases(suite):
            if not case.get("name"):
                print(f"{path}: a testcase without a name")
                return 1
            try:
                t = float(case.get("time", "0"))
            except ValueError:
                print(f"{path}: testcase {case.get('name')}: time {case.get('time')!r} is no number")
                return 1
            timed += t > 0
            tags = {c.tag for c in case}
            status = ("failed" if "failure" in tags else "error" if "error" in tags
                      else "skipped" if "skipped" in tags else "success")
            counts[status] += 1
    print(" ".join(f"{k} {v}" for k, v in counts.items()) + f" timed {timed}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
