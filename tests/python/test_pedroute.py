"""The Python API (python/module.cpp) against independent references: the CLI's own files, analytic
distances, invariants. Run by ctest (`python_api`) with PYTHONPATH at the built module and
PEDROUTE_BIN / PEDROUTE_SOURCE_DIR set."""
import copy
import json
import os
import pathlib
import resource
import signal
import sqlite3
import subprocess
import tempfile
import threading

import numpy as np
import pytest

import pedroute

SRC = pathlib.Path(os.environ["PEDROUTE_SOURCE_DIR"])
BIN = os.environ["PEDROUTE_BIN"]
CORRIDOR = SRC / "scenarios" / "corridor.json"
BOTTLENECK = SRC / "scenarios" / "bottleneck.json"
FIGURE1 = SRC / "scenarios" / "figure1-obstacle.json"
CONCOURSE = SRC / "cases" / "station-concourse" / "scenario.json"


def test_round_trip_dict_equals_file_defaults():
    s = pedroute.Scenario.load(str(BOTTLENECK))
    d = s.to_dict()
    again = pedroute.Scenario.from_dict(d)
    assert again.to_dict() == d
    assert again.name == s.name
    # The dict is what the CLI writes for the same scenario (scenario_to_json in both).
    assert d == json.loads(json.dumps(d))
    again.validate()


def test_errors_carry_file_pointer_and_reason(tmp_path):
    d = json.loads(CORRIDOR.read_text())
    d["demand"][0]["count"] = -3
    with pytest.raises(pedroute.ScenarioError) as e:
        pedroute.Scenario.from_dict(d)
    assert e.value.file == "<dict>"
    assert e.value.pointer == "/demand/0/count"
    assert e.value.reason
    assert isinstance(e.value, ValueError)
    with pytest.raises(pedroute.ScenarioError) as e:
        pedroute.Scenario.load(str(tmp_path / "missing.json"))
    assert e.value.file.endswith("missing.json")
    with pytest.raises(pedroute.ScenarioError) as e:
        pedroute.distance_field(pedroute.Scenario.load(str(CORRIDOR)), "nowhere")
    assert e.value.pointer == "/geometry/areas"


class Shape:
    """Stands for a shapely geometry: anything with a .wkt goes in as its text."""

    def __init__(self, wkt):
        self.wkt = wkt


def test_from_wkt_simulates_as_the_equivalent_json_scenario():
    # The seed's Figure 1 corridor as two walkable polygons, the obstacle a hole of the right one.
    d = json.loads(FIGURE1.read_text())
    d["geometry"]["walkable"] = [[[0, 0], [5, 0], [5, 6], [0, 6]],
                                 {"outer": [[5, 0], [20, 0], [20, 6], [5, 6]],
                                  "holes": [[[8, 2.5], [12, 2.5], [12, 4.5], [8, 4.5]]]}]
    d["geometry"]["obstacles"] = []
    reference = pedroute.Scenario.from_dict(d)
    walkable = ("MULTIPOLYGON(((0 0, 5 0, 5 6, 0 6, 0 0)),"
                " ((5 0, 20 0, 20 6, 5 6, 5 0), (8 2.5, 12 2.5, 12 4.5, 8 4.5, 8 2.5)))")
    areas = {"origin": ("origin", "POLYGON((0 0, 2 0, 2 6, 0 6, 0 0))"),
             "destination": ("destination", Shape("POLYGON((18 0, 20 0, 20 6, 18 6, 18 0))"))}
    lines = {"gap-below": ((10, 0), (10, 2.5)), "gap-above": ((10, 4.5), (10, 6))}
    sections = {k: v for k, v in d.items() if k != "geometry"}
    s = pedroute.Scenario.from_wkt(Shape(walkable), areas, lines=lines, **sections)
    assert s.areas == reference.areas and s.name == reference.name
    assert s.walkable_wkt() == reference.walkable_wkt()
    a, b = pedroute.simulate(reference, seed=2), pedroute.simulate(s, seed=2)
    assert len(a.trajectories) == len(b.trajectories) > 0
    for column in ("frame", "id", "x", "y", "vx", "vy"):
        assert np.array_equal(a.trajectories[column], b.trajectories[column]), column
    assert a.summary == b.summary
    assert a.summary["lines"]["gap-below"][0] + a.summary["lines"]["gap-above"][0] == d["demand"][0]["count"]


def test_from_wkt_stairs_run_as_the_file_s_stairs():
    # The shipped stair-congestion scenario with its geometry as WKT: same stair, same run.
    d = json.loads((FIGURE1.parent / "stair-congestion.json").read_text())
    reference = pedroute.Scenario.from_dict(d)
    walkable = "MULTIPOLYGON(((-5 -3, 0 -3, 0 5, -5 5, -5 -3)), ((0 0, 16.5 0, 16.5 2, 0 2, 0 0)))"
    areas = {"room": ("origin", "POLYGON((-5 -3, 0 -3, 0 5, -5 5, -5 -3))"),
             "exit": ("destination", "POLYGON((16 0, 16.5 0, 16.5 2, 16 2, 16 0))")}
    lines = {"corridor": ((0.5, 0), (0.5, 2)), "stair": ((12, 0), (12, 2))}
    stairs = {"flight": (Shape("POLYGON((12 0, 15 0, 15 2, 12 2, 12 0))"), (1, 0), 0.46, 0.6)}
    sections = {k: v for k, v in d.items() if k != "geometry"}
    s = pedroute.Scenario.from_wkt(walkable, areas, lines=lines, stairs=stairs, **sections)
    got, want = s.to_dict()["geometry"]["stairs"][0], reference.to_dict()["geometry"]["stairs"][0]
    assert sorted(map(tuple, got.pop("polygon"))) == sorted(map(tuple, want.pop("polygon")))  # WKT orients the ring
    assert got == want
    d["demand"][0]["count"] = 20  # a short run is enough to compare
    a = pedroute.simulate(pedroute.Scenario.from_dict(d), seed=3)
    sections["demand"] = d["demand"]
    b = pedroute.simulate(pedroute.Scenario.from_wkt(walkable, areas, lines=lines, stairs=stairs, **sections), seed=3)
    assert np.array_equal(a.trajectories["x"], b.trajectories["x"])
    with pytest.raises(pedroute.ScenarioError) as e:
        pedroute.Scenario.from_wkt(walkable, areas, stairs={"flight": ("POLYGON((12 0, 15 0", (1, 0), 0.46, 0.6)}, **sections)
    assert e.value.pointer == "/geometry/stairs/0/polygon"
    with pytest.raises(pedroute.ScenarioError) as e:
        pedroute.Scenario.from_wkt(walkable, areas, stairs={"flight": (stairs["flight"][0], (1, 0), 0.0, 0.6)}, **sections)
    assert e.value.pointer == "/geometry/stairs/0/speed_factor_up"
    with pytest.raises(TypeError):
        pedroute.Scenario.from_wkt(walkable, areas, stairs={"flight": ("POLYGON((12 0, 15 0, 15 2, 12 2, 12 0))", (1, 0))})


def test_from_wkt_errors_name_pointer_and_reason():
    room = "POLYGON((0 0, 10 0, 10 4, 0 4, 0 0))"
    areas = {"o": ("origin", "POLYGON((0 0, 2 0, 2 4, 0 4, 0 0))"), "d": ("destination", "POLYGON((8 0, 10 0, 10 4, 8 4, 8 0))")}
    with pytest.raises(pedroute.ScenarioError) as e:
        pedroute.Scenario.from_wkt("POLYGON((0 0, 10 0, 10 4", areas)
    assert (e.value.file, e.value.pointer) == ("<wkt>", "/geometry/walkable")
    assert e.value.reason.startswith("invalid WKT")
    with pytest.raises(pedroute.ScenarioError) as e:
        pedroute.Scenario.from_wkt("LINESTRING(0 0, 10 0)", areas)
    assert "expected POLYGON or MULTIPOLYGON" in e.value.reason
    with pytest.raises(pedroute.ScenarioError) as e:
        pedroute.Scenario.from_wkt(room, dict(areas, d=("destinaton", areas["d"][1])))
    assert e.value.pointer == "/geometry/areas/1/kind" and "did you mean 'destination'" in e.value.reason
    with pytest.raises(pedroute.ScenarioError) as e:
        pedroute.Scenario.from_wkt(room, areas, demand=[{"origin": "o", "destination": "nowhere", "count": 3}])
    assert e.value.pointer.startswith("/demand/0/destination")
    with pytest.raises(pedroute.ScenarioError) as e:
        pedroute.Scenario.from_wkt(room, areas, geometry={})
    assert e.value.pointer == "/geometry"
    with pytest.raises(TypeError):
        pedroute.Scenario.from_wkt(room, {"o": "origin"})
    with pytest.raises(TypeError):
        pedroute.Scenario.from_wkt(42, areas)


def test_distance_field_is_the_straight_line_distance_in_a_corridor():
    s = pedroute.Scenario.load(str(CORRIDOR))
    f = pedroute.distance_field(s, "end", wall_penalty=False)
    g = f["grid"]
    values, walkable = f["values"], f["walkable"]
    assert values.shape == (g["ny"], g["nx"]) and walkable.shape == values.shape
    x = g["x0"] + (np.arange(g["nx"]) + 0.5) * g["cell_size"]
    # The target is the strip 39 <= x <= 40: distance to it is 39 - x for cells left of it.
    left = x < 38.5
    for j in range(g["ny"]):
        if walkable[j].any():
            err = np.abs(values[j, left] - (39.0 - x[left]))
            assert err.max() < 0.02, err.max()
    assert np.all(np.isfinite(values[walkable]))


def test_routes_have_areas_as_wkt_and_arrays():
    s = pedroute.Scenario.load(str(SRC / "scenarios" / "figure1-obstacle.json"))
    routes = pedroute.routes(s)
    assert len(routes) >= 2
    lengths = [r["length_m"] for r in routes]
    assert lengths == sorted(lengths)  # route 1 is the shortest
    for r in routes:
        for a in r["intermediate_areas"]:
            assert a["wkt"].startswith("POLYGON")
            assert a["outline"].ndim == 2 and a["outline"].shape[1] == 2
    with_routes = pedroute.with_routes(s)
    assert len(with_routes.to_dict()["demand"][0]["routes"]) == len(routes)


@pytest.fixture(scope="module")
def cli_bottleneck_run(tmp_path_factory):
    """`pedroute simulate` of the bottleneck at seed 3 (the CLI's own files, the reference)."""
    out = tmp_path_factory.mktemp("cli") / "bottleneck-seed3"
    subprocess.run([BIN, "simulate", str(BOTTLENECK), "--seed", "3", "--out", str(out)], check=True,
                   stdout=subprocess.DEVNULL)
    return out


def test_simulate_trajectories_equal_the_cli_sqlite_bit_for_bit(cli_bottleneck_run):
    out = cli_bottleneck_run
    con = sqlite3.connect(out / "trajectories.sqlite")
    rows = np.array(con.execute("SELECT frame, id, pos_x, pos_y FROM trajectory_data ORDER BY frame, id").fetchall())
    r = pedroute.simulate(pedroute.Scenario.load(str(BOTTLENECK)), seed=3)
    t = r["trajectories"]
    assert len(t) == len(rows)
    assert np.array_equal(t["frame"], rows[:, 0].astype(np.int64))
    assert np.array_equal(t["id"], rows[:, 1].astype(np.int64))
    assert np.array_equal(t["x"], rows[:, 2]) and np.array_equal(t["y"], rows[:, 3])  # exact, not close
    fps = float(dict(con.execute("SELECT key, value FROM metadata").fetchall())["fps"])
    assert r["fps"] == pytest.approx(fps)
    summary = json.loads((out / "summary.json").read_text())
    assert r["summary"]["last_arrival_s"] == summary["last_arrival_s"]
    assert r["summary"]["created"] == len(r["pedestrians"])


def test_to_sqlite_writes_the_cli_trajectory_file_byte_for_byte(cli_bottleneck_run, tmp_path):
    r = pedroute.simulate(pedroute.Scenario.load(str(BOTTLENECK)), seed=3)
    path = tmp_path / "from-python.sqlite"
    r.to_sqlite(str(path))
    reference = cli_bottleneck_run / "trajectories.sqlite"
    # Row for row, in the order stored, every column (positions, orientations) exact.
    tables = ("trajectory_data", "metadata", "geometry", "frame_data")
    mine, cli = sqlite3.connect(path), sqlite3.connect(reference)
    for table in tables:
        assert mine.execute(f"SELECT * FROM {table} ORDER BY rowid").fetchall() == \
            cli.execute(f"SELECT * FROM {table} ORDER BY rowid").fetchall(), table
    assert mine.execute("SELECT sql FROM sqlite_master ORDER BY name").fetchall() == \
        cli.execute("SELECT sql FROM sqlite_master ORDER BY name").fetchall()
    # The same writer on the same frames: the same bytes, so the JuPedSim layout that
    # tests/unit/outputs_test.cpp checks on the writer is this file's too.
    assert path.read_bytes() == reference.read_bytes()
    # What PedPy's loaders read: positions by (frame, id), the fps, the walkable area of every frame.
    rows = np.array(mine.execute("SELECT frame, id, pos_x AS x, pos_y AS y FROM trajectory_data ORDER BY frame, id").fetchall())
    t = r.trajectories
    assert np.array_equal(rows[:, 2], t["x"]) and np.array_equal(rows[:, 3], t["y"])
    assert float(dict(mine.execute("SELECT key, value FROM metadata").fetchall())["fps"]) == pytest.approx(r.fps)
    wkt = mine.execute("SELECT DISTINCT wkt FROM frame_data JOIN geometry ON geometry_hash = hash").fetchall()
    assert wkt == [(pedroute.Scenario.load(str(BOTTLENECK)).walkable_wkt(),)]
    with pytest.raises(ValueError):
        t["x"][0] = 0.0  # read-only: to_sqlite() writes what the run recorded
    (tmp_path / "a-file").write_text("")
    with pytest.raises(OSError) as e:
        r.to_sqlite(str(tmp_path / "a-file" / "t.sqlite"))
    assert e.value.filename.startswith(str(tmp_path / "a-file"))


def test_pedestrians_name_their_exit_and_entry_delay_as_the_cli_csv(tmp_path):
    """A destination set and timetable batches (the concourse): each pedestrian's exit, due time and
    wait for room equal the CLI's pedestrians.csv for the same seed."""
    import csv
    out = tmp_path / "concourse"
    subprocess.run([BIN, "simulate", str(CONCOURSE), "--seed", "6", "--no-trajectories", "--out", str(out)],
                   check=True, stdout=subprocess.DEVNULL)
    with open(out / "pedestrians.csv", newline="") as f:
        cli = {int(row["id"]): row for row in csv.DictReader(f)}
    mine = pedroute.simulate(pedroute.Scenario.load(str(CONCOURSE)), seed=6).pedestrians
    assert len(mine) == len(cli)
    for p in mine:
        row = cli[p["id"]]
        assert p["exit"] == (row["exit"] or None)
        assert p["scheduled_s"] == pytest.approx(float(row["scheduled_s"]), abs=1e-9)
        assert p["entry_delay_s"] == pytest.approx(float(row["entry_delay_s"]), abs=1e-9)
    exits = {p["exit"] for p in mine if p["exit"] is not None}
    assert len(exits) >= 2 and exits <= {"platform A", "platform B", "platform C"}
    assert max(p["entry_delay_s"] for p in mine) > 0.0  # a tram batch waits for room
    assert min(p["entry_delay_s"] for p in mine) >= 0.0


def test_run_result_reads_like_the_first_cuts_dict():
    r = pedroute.simulate(pedroute.Scenario.load(str(CORRIDOR)), seed=1)
    assert list(r.keys()) == ["summary", "trajectories", "fps", "pedestrians"] == list(r)
    assert "summary" in r and "nothing" not in r
    assert r["summary"] is not None and r["summary"] == r.summary and r["fps"] == r.fps
    assert r["trajectories"] is r.trajectories
    with pytest.raises(KeyError):
        r["nothing"]


def small_study_scenario():
    d = json.loads(FIGURE1.read_text())  # 30 pedestrians, two routes around the obstacle
    d["output"]["density_times_s"] = [5]
    return d, pedroute.Scenario.from_dict(d)


def test_study_columns_satisfy_their_invariants(tmp_path):
    d, s = small_study_scenario()
    r = pedroute.study(s, replications=3, seed=1, out=tmp_path / "study", threads=2)
    count = d["demand"][0]["count"]
    table, runs = r["table1"], r["runs"]
    assert table["runs"] == 3 and set(runs) == {"before", "equilibrium", "one_shot"} == set(table) - {"runs"}
    for column, fields in runs.items():
        assert list(fields["seed"]) == [1, 2, 3]
        assert np.all(fields["created"] == count) and np.all(fields["arrived"] == count), column  # arrivals = demand
        assert not fields["timed_out"].any()
        # Everyone passes the obstacle once, below or above it.
        assert np.all(fields["line_gap-below"] + fields["line_gap-above"] == count), column
        # Table 1 is the mean and sd of the per-run values (runs.csv keeps 4 decimals).
        t = fields["mean_travel_time_s"]
        assert table[column]["average"]["mean"] == pytest.approx(t.mean(), abs=1e-4)
        assert table[column]["average"]["sd"] == pytest.approx(t.std(ddof=1), abs=1e-3)
        assert table[column]["last"]["mean"] == pytest.approx(fields["last_arrival_s"].mean(), abs=1e-4)
        assert np.all(fields["last_arrival_s"] >= t)
    # The equilibrium column: the equal start's assignment converged by the method's criterion (the
    # seed's: spread of the routes' mean times), and its runs walk exactly its final counts.
    equal, settings = r["assignment"]["equal"], s.to_dict()["assignment"]
    assert set(r["assignment"]) == {"equal"}  # the default configuration's one start
    assert settings["method"] == "seed" and equal["converged"]
    assert equal["iterations"][-1]["spread_s"] <= settings["spread_tolerance_s"]
    eq = runs["equilibrium"]
    for below, above in zip(eq["line_gap-below"], eq["line_gap-above"]):
        assert sorted((below, above)) == sorted(equal["final_counts"])
    assert r["out"] == str(tmp_path / "study") and (tmp_path / "study" / "report.html").stat().st_size > 0


def test_study_follows_its_configuration():
    d, _ = small_study_scenario()
    # A line name with a comma is quoted in runs.csv and read back whole.
    assert [l["name"] for l in d["geometry"]["lines"]] == ["gap-below", "gap-above"]
    d["geometry"]["lines"][0]["name"] = "gap, below"
    s = pedroute.Scenario.from_dict(d)
    config = {"assignment_starts": ["shortest-97", "equal"],
              "columns": [{"key": "eq97", "title": "from 97 %", "routing": "equilibrium", "start": "shortest-97"},
                          {"key": "direct", "title": "shortest path", "routing": "shortest"}]}
    r = pedroute.study(s, replications=2, config=config)
    assert list(r["runs"]) == ["eq97", "direct"] and set(r["table1"]) == {"runs", "eq97", "direct"}
    assert set(r["assignment"]) == {"equal", "shortest-97"}
    final = r["assignment"]["shortest-97"]["final_counts"]
    for below, above in zip(r["runs"]["eq97"]["line_gap, below"], r["runs"]["eq97"]["line_gap-above"]):
        # 29 of 30 on one route: the crowd may push one of them round the obstacle's front into the
        # other gap (seen in one run), so the walked counts match the final counts to one pedestrian.
        assert below + above == sum(final)
        assert abs(sorted((below, above))[0] - sorted(final)[0]) <= 1
    with pytest.raises(pedroute.ScenarioError) as e:
        pedroute.study(s, replications=1, config={"columns": [{"key": "x", "routing": "sideways"}]})
    assert e.value.file == "<dict>" and e.value.pointer.startswith("/columns/0")
    # A column key names files: a path separator or a comma in it is refused, with its pointer.
    for key in ["../up", "a,b", ""]:
        with pytest.raises(pedroute.ScenarioError) as e:
            pedroute.study(s, replications=1, config={"columns": [{"key": key, "routing": "shortest"}]})
        assert e.value.pointer == "/columns/0/key", key


def test_study_without_out_leaves_no_files_and_ctrl_c_stops_it(tmp_path, monkeypatch):
    _, s = small_study_scenario()
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path / "tmp"))
    (tmp_path / "tmp").mkdir()
    r = pedroute.study(s, replications=1)
    assert r["out"] is None and r["table1"]["runs"] == 1
    assert list((tmp_path / "tmp").iterdir()) == []
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        pedroute.study(s, replications=200, out=tmp_path / "long")
    timer.join()
    assert not (tmp_path / "long").exists()  # as `pedroute study`: only the stage cache is kept
    assert [p.name for p in (tmp_path / "long.partial").iterdir()] == ["cache"]


def agents_table(a):
    """agents() rows by id, for comparing with trajectory rows."""
    order = np.argsort(a["id"])
    return {k: v[order] for k, v in a.items()}


def test_stepping_to_the_end_is_simulate_bit_for_bit():
    s = pedroute.Scenario.load(str(BOTTLENECK))
    reference = pedroute.simulate(s, seed=3)
    sim = pedroute.Simulation(s, seed=3)
    dt = s.to_dict()["model"]["time_step_s"]
    stride = round(1 / (reference.fps * dt))
    assert sim.step(20 * stride) and sim.time == 20 * stride * dt
    # agents() now is the state the 21st output frame records (frame 20, before its step).
    now, t = agents_table(sim.agents()), reference.trajectories
    frame = t[t["frame"] == 20]
    assert np.array_equal(now["id"], frame["id"]) and np.array_equal(now["x"], frame["x"])
    assert np.array_equal(now["vy"], frame["vy"])
    assert np.all(now["route"] == -1) and set(now["target"]) == {s.areas.index("exit")}
    assert sim.target_names[s.areas.index("exit")] == "exit"
    while sim.step(7):  # any stride of steps
        pass
    assert not sim.step()  # ended: stays ended
    r = sim.result()
    assert r is sim.result()
    assert len(r.trajectories) == len(t)
    for column in t.dtype.names:
        assert np.array_equal(r.trajectories[column], t[column]), column
    assert json.dumps(r.summary) == json.dumps(reference.summary)  # NaN-aware and exact
    assert json.dumps(r.pedestrians) == json.dumps(reference.pedestrians)
    with pytest.raises(RuntimeError):
        sim.step()


def test_an_added_agent_walks_to_its_destination_and_bad_spots_are_refused():
    s = pedroute.Scenario.load(str(BOTTLENECK))
    sim = pedroute.Simulation(s, seed=1)
    sim.step(40)
    crowd = sim.agents()
    n = len(pedroute.simulate(s, seed=1).pedestrians)
    new = sim.add_agent(12.0, 5.0, group="evacuees", v0=1.2, radius=0.2)
    assert new == n  # ids continue after the demand's
    a = sim.agents()
    mine = a["id"] == new
    assert (a["x"][mine], a["y"][mine], a["v0"][mine], a["radius"][mine]) == (12.0, 5.0, 1.2, 0.2)
    assert a["target"][mine] == s.areas.index("exit")
    for x, y, why in [(10.15, 2.0, "not walkable"), (12.0, 0.1, "from a wall"),
                      (crowd["x"][0] + 0.1, crowd["y"][0], f"overlaps pedestrian {crowd['id'][0]}"),
                      (12.0, 5.3, f"overlaps pedestrian {new}")]:
        with pytest.raises(ValueError, match=why):
            sim.add_agent(x, y, radius=0.2)
    for kwargs, why in [({"group": 3}, "no demand group 3"), ({"group": "nobody"}, "no demand group named"),
                        ({"route": 2}, "no routes"), ({"v0": 50.0}, "v0"), ({"radius": 2.0}, "radius")]:
        with pytest.raises(ValueError, match=why):
            sim.add_agent(12.0, 8.0, **kwargs)
    while sim.step(100):
        pass
    r = sim.result()
    p = r.pedestrians[new]
    assert p["created_s"] == pytest.approx(40 * 0.05) and p["premovement_s"] == 0.0
    # It walks the 2 m to the exit (x >= 14) at no more than its top speed (1.3 v0 in the model) and arrives.
    assert np.isfinite(p["arrival_s"]) and p["arrival_s"] - p["created_s"] >= (14.0 - 12.0) / (1.3 * 1.2) - 0.1
    assert r.summary["created"] == n + 1 and r.summary["present_at_end"] == 0
    rows = r.trajectories[r.trajectories["id"] == new]
    assert rows["x"][0] == 12.0 and rows["x"][-1] < 14.0 <= rows["x"][-1] + 1.2 * 1.3 * 0.1 + 1e-9


def test_set_route_sends_a_pedestrian_to_the_other_routes_first_area():
    s = pedroute.with_routes(pedroute.Scenario.load(str(FIGURE1)))
    routes = s.to_dict()["demand"][0]["routes"]
    assert len(routes) == 2
    sim = pedroute.Simulation(s, seed=4)
    sim.step(10)
    a = sim.agents()
    below = a["id"][a["route"] == 0]
    assert len(below) > 0
    pid = int(below[0])
    sim.set_route(pid, 1)
    a = sim.agents()
    names = sim.target_names
    assert a["route"][a["id"] == pid] == 1
    assert names[int(a["target"][a["id"] == pid][0])] == routes[1]["areas"][0]
    with pytest.raises(ValueError, match="routes 0 to 1"):
        sim.set_route(pid, 2)
    with pytest.raises(ValueError, match="not walking"):
        sim.set_route(10_000, 0)
    while sim.step(100):
        pass
    switched = sim.result()
    unswitched = pedroute.simulate(s, seed=4)
    # Where it passes the obstacle (x = 10): below it (y < 2.5) on route 0, above (y > 4.5) after the switch.
    def y_at_obstacle(run):
        t = run.trajectories
        rows = t[(t["id"] == pid) & (np.abs(t["x"] - 10.0) < 0.3)]
        assert len(rows) > 0
        return rows["y"]
    assert np.all(y_at_obstacle(unswitched) < 2.5)
    assert np.all(y_at_obstacle(switched) > 4.5)
    assert switched.pedestrians[pid]["route"] == 1 and unswitched.pedestrians[pid]["route"] == 0
    assert np.isfinite(switched.pedestrians[pid]["arrival_s"])


def test_the_gil_is_released_while_cpp_runs():
    s = pedroute.Scenario.load(str(BOTTLENECK))
    sequential = [pedroute.simulate(s, seed=k)["summary"] for k in (1, 2)]
    results = {}

    def run(k):
        results[k] = pedroute.simulate(s, seed=k)["summary"]

    threads = [threading.Thread(target=run, args=(k,)) for k in (1, 2)]
    for th in threads:
        th.start()
    spins = 0
    while any(th.is_alive() for th in threads):  # Python keeps running while both simulate
        spins += 1
    for th in threads:
        th.join()
    assert [results[1], results[2]] == sequential  # concurrent runs are the same pure functions
    assert spins > 1000, spins


def test_callback_and_ctrl_c():
    s = pedroute.Scenario.load(str(BOTTLENECK))
    frames = []
    pedroute.simulate(s, seed=1, callback=lambda f, t, n: frames.append((f, t, n)), callback_every=10)
    assert frames and all(f % 10 == 0 for f, _, _ in frames)
    assert [f for f, _, _ in frames] == sorted(f for f, _, _ in frames)

    def interrupt(frame, t, n):
        if frame == 20:
            signal.raise_signal(signal.SIGINT)

    with pytest.raises(KeyboardInterrupt):
        pedroute.simulate(s, seed=1, callback=interrupt, callback_every=1)


def test_memory_does_not_grow_over_100_runs():
    d = json.loads(CORRIDOR.read_text())
    s = pedroute.Scenario.from_dict(d)
    for k in range(20):
        pedroute.simulate(s, seed=k)
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # KiB
    for k in range(100):
        r = pedroute.simulate(s, seed=k)
        del r
    after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    assert after - before < 4096, (before, after)


def test_memory_does_not_grow_over_100_stepped_runs():
    s = pedroute.Scenario.load(str(CORRIDOR))

    def stepped(seed):
        sim = pedroute.Simulation(s, seed=seed)
        sim.add_agent(20.0, 1.0, v0=1.0, radius=0.2)
        while sim.step(25):
            sim.agents()
        return sim.result().summary["created"]

    for k in range(20):
        stepped(k)
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # KiB
    for k in range(100):
        stepped(k)
    after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    assert after - before < 4096, (before, after)


def test_docs_python_md_example_runs(tmp_path):
    """docs/python.md's worked example, executed as written (with matplotlib's Agg backend)."""
    text = (SRC / "docs" / "python.md").read_text()
    blocks = text.split("```python\n")[1:]
    code = "\n".join(b.split("```")[0] for b in blocks)
    assert "pedroute.simulate" in code
    env = dict(os.environ, MPLBACKEND="Agg")
    subprocess.run(["/usr/bin/python3", "-c", code], check=True, cwd=tmp_path, env=env)
    assert (tmp_path / "trajectories.png").stat().st_size > 10000


def test_verify_quick_is_the_cli_s_report_and_leaves_no_files(tmp_path, monkeypatch):
    cli = tmp_path / "cli"
    r = subprocess.run([BIN, "verify", "--quick", "--threads", "2", "--out", str(cli)], capture_output=True, text=True)
    assert r.returncode in (0, 1), r.stderr
    want = json.loads((cli / "results.json").read_text())
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path / "tmp"))
    (tmp_path / "tmp").mkdir()
    got = pedroute.verify(quick=True, threads=2)
    assert got["out"] is None
    assert list((tmp_path / "tmp").iterdir()) == []
    verdicts = [t["verdict"] for t in got["results"]["tests"]]
    assert (got["passed"], got["failed"], got["not_applicable"]) == (
        verdicts.count("pass"), verdicts.count("fail"), verdicts.count("not applicable"))
    assert (got["failed"] > 0) == (r.returncode == 1)  # the CLI's exit status says the same
    want.pop("seconds")
    got["results"].pop("seconds")
    assert got["results"] == want  # every check, note and verdict as the CLI measured it


def test_verify_model_errors_name_the_pointer_and_ctrl_c_stops_it(tmp_path):
    with pytest.raises(pedroute.ScenarioError) as e:
        pedroute.verify(out=tmp_path / "bad", model={"model": {"parameters": {"tau_s": -1}}})
    assert (e.value.file, e.value.pointer) == ("<dict>", "/model/parameters/tau_s")
    assert not (tmp_path / "bad").exists()  # checked before anything is written
    with pytest.raises(pedroute.ScenarioError) as e:
        pedroute.verify(out=tmp_path / "bad", model=tmp_path / "missing.json")
    assert e.value.file.endswith("missing.json")
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        pedroute.verify(out=tmp_path / "stopped", quick=True, threads=2)
    timer.join()
    assert not (tmp_path / "stopped" / "results.json").exists()  # stopped before the report
