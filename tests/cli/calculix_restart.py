#!/usr/bin/env python3
"""Splits an exported tbeam deck's one *DYNAMIC step in two at the given time:
the second *STEP restarts ccx's integrator (its initial acceleration is
recomputed) and kicks the solution, the trap a two-step deck falls into.
Usage: calculix_restart.py DECK.inp T_SPLIT > RESTARTED.inp"""
import re
import sys

deck, t_split = open(sys.argv[1]).read(), float(sys.argv[2])
m = re.search(r"(\*STEP, INC=(\d+)\n\*DYNAMIC, DIRECT, ALPHA=([^\n]*)\n)([^,\n]+), ([^\n]+)\n", deck)
if not m:
    sys.exit("no *DYNAMIC, DIRECT step found")
dt, t_end = float(m.group(4)), float(m.group(5))
if not 0 < t_split < t_end:
    sys.exit(f"split time {t_split} outside (0, {t_end})")
t1 = round(t_split / dt) * dt
first = f"{m.group(1)}{m.group(4)}, {t1!r}\n"
deck = deck[: m.start()] + first + deck[m.end():]
second = (f"*STEP, INC={m.group(2)}\n*DYNAMIC, DIRECT, ALPHA={m.group(3)}\n"
          f"{m.group(4)}, {t_end - t1!r}\n*END STEP\n")
sys.stdout.write(deck.rstrip("\n") + "\n" + second)
