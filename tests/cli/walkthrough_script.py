#!/usr/bin/env python3
"""Prints the commands of the CalculiX walk-through in docs/external-codes.md
(the first ```sh block under "## CalculiX, step by step"), with its
continuation lines joined, as a shell runs them: calculix_walkthrough.sh runs
them as written. Usage: walkthrough_script.py docs/external-codes.md > script.sh"""
import sys

text = open(sys.argv[1]).read()
section = text[text.index("## CalculiX, step by step\n"):]
block = section[section.index("```sh\n") + len("```sh\n"):]
block = block[: block.index("\n```\n")]
commands = block.replace("\\\n", " ").splitlines()
if len(commands) < 3 or not commands[0].startswith("tbeam export calculix "):
    sys.exit("the walk-through is not export, ccx, verify: " + block)
print("\n".join(commands))
