#!/usr/bin/python3
"""A plan with many walls for whole-command timings: a 150 m x 150 m hall, square pillars 0.5 m wide
every PITCH m (3: 2450 pillars, 9 800 wall segments; 6: 625), 200 pedestrians walking west to east
for 5 s at 0.15 m cells.

    bench/pillar_hall.py PITCH > /tmp/pillars.json
    hyperfine -r 3 -N 'build/release/pedroute validate /tmp/pillars.json'
"""
import json
import sys

pitch = float(sys.argv[1]) if len(sys.argv) == 2 else sys.exit(__doc__)
L = 150.0
pillars = []
x = 2.0
while x + 0.5 < L - 2.0:
    y = 2.0
    while y + 0.5 < L:
        pillars.append([[x, y], [x + 0.5, y], [x + 0.5, y + 0.5], [x, y + 0.5]])
        y += pitch
    x += pitch
json.dump({
    "name": "pillar-hall",
    "description": f"Scale probe: a 150 m hall with {len(pillars)} pillars every {pitch:g} m (bench/pillar_hall.py).",
    "geometry": {
        "walkable": [[[0, 0], [L, 0], [L, L], [0, L]]],
        "obstacles": pillars,
        "areas": [
            {"name": "start", "kind": "origin", "polygon": [[0, 0], [1.5, 0], [1.5, L], [0, L]]},
            {"name": "end", "kind": "destination", "polygon": [[L - 1.5, 0], [L, 0], [L, L], [L - 1.5, L]]},
        ],
    },
    "demand": [{"name": "walkers", "origin": "start", "destination": "end", "count": 200}],
    "grid": {"cell_size": 0.15},
    "model": {"max_time_s": 5},
    "output": {"density_times_s": []},
}, sys.stdout)
