#!/usr/bin/env python3
"""Prints the script entries of the CI job in docs/external-codes.md (the
```yaml block of `calculix-gate:`), one per line as a shell runs them, without
the set-up entries (apt-get, cmake --install): calculix_external.sh runs them
as written. Usage: ci_job_script.py docs/external-codes.md > script.sh"""
import re
import sys

text = open(sys.argv[1]).read()
block = text[text.index("```yaml\ncalculix-gate:"):]
block = block[: block.index("\n```\n")]
script = block[block.index("  script:\n"): block.index("\n  artifacts:")]
entries = re.findall(r"^    - (.*)$", script, re.M)
if len(entries) < 3 or len(entries) != len([l for l in script.splitlines()[1:] if l.strip()]):
    sys.exit("the job's script is not one entry per line: " + script)
for e in entries:
    if not re.match(r"(apt-get|cmake --install) ", e):
        print(e)
