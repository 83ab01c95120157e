"""scripts/bench-report: docs/benchmarks.md's generated tables agree with the records in
docs/bench/, old records read, and `cycleshade bench --json` writes what the script reads.
Needs nothing of the module; only the last test runs the cycleshade program."""
import json
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "bench-report"


def bench_report(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True, text=True,
                          timeout=60)


def bench_row(scenario, mode, ms, **more):
    """A row as the first records have them (no provenance, no per-frame statistics)."""
    row = {"scenario": scenario, "mode": mode, "eval": "lut", "aa": False, "backend": "cpu", "renderer": "embree",
           "width": 1400, "height": 1100, "triangles": 2, "frames": 5, "ms_per_frame": ms, "fps": 1000 / ms,
           "mpixel_per_s": 1.54 * 1000 / ms, "mtriangle_per_s": 0.0, "peak_rss_mb": 30.0}
    row.update(more)
    return row


def test_docs_match_records():
    doc = (ROOT / "docs" / "benchmarks.md").read_text()
    for record in ("docs/bench/llvmpipe-2core.json", "docs/bench/cpu-embree-2core.json"):
        assert f"<!-- bench-report: {record} -->" in doc, record
    r = bench_report("--check", ROOT / "docs" / "benchmarks.md")
    assert r.returncode == 0, r.stderr


def test_every_stored_record_reads():
    r = bench_report()
    assert r.returncode == 0, r.stderr
    for record in (ROOT / "docs" / "bench").glob("*.json"):
        assert f"From `docs/bench/{record.name}`" in r.stdout


def test_an_old_record_says_what_it_does_not_carry(tmp_path):
    record = tmp_path / "old.json"
    record.write_text(json.dumps([bench_row("quad", "phong", 20.0), bench_row("quad", "cycle", 25.0)]))
    r = bench_report(record)
    assert r.returncode == 0, r.stderr
    for field in ("machine", "commit", "date"):
        assert f"{field} not recorded" in r.stdout
    assert "renderer embree on the cpu backend" in r.stdout
    assert "median ms" not in r.stdout  # no column of nothing but "not recorded"
    assert "| quad | cycle | lut | off | 2 | 25.00 | 40.0 | 1.25 | 31.5 MB |" in r.stdout  # x Phong from the file's rows


def test_a_new_record_shows_where_it_ran_and_its_frame_times(tmp_path):
    where = {"commit": "abc1234", "date": "2026-12-17T11:02:54Z", "cpu": "Some CPU", "threads": 2,
             "build_type": "Release", "embree_version": "3.13.5", "tbb_version": "2021.8",
             "command_line": "cycleshade bench --backend cpu"}
    record = tmp_path / "new.json"
    record.write_text(json.dumps([bench_row("car", "phong", 10.0, ms_min=9.0, ms_median=9.5, ms_max=12.0, **where),
                                  bench_row("car", "hatched", 15.0, ms_min=14.0, ms_median=14.5, ms_max=18.0,
                                            **where)]))
    r = bench_report(record)
    assert r.returncode == 0, r.stderr
    for text in ("machine Some CPU, 2 threads", "commit abc1234", "date 2026-12-17T11:02:54Z", "build Release",
                 "Embree 3.13.5, TBB 2021.8", "`cycleshade bench --backend cpu`", "| median ms | min ms | max ms |",
                 "| car | hatched | lut | off | 2 | 15.00 | 14.50 | 14.00 | 18.00 | 66.7 | 1.50 |"):
        assert text in r.stdout, text


def test_check_finds_a_drifted_table_and_update_mends_it(tmp_path):
    record = tmp_path / "run.json"
    record.write_text(json.dumps([bench_row("quad", "phong", 20.0)]))
    doc = tmp_path / "doc.md"
    doc.write_text(f"# Title\n\n<!-- bench-report: {record} -->\n| a hand-made table |\n"
                   "<!-- /bench-report -->\n\nEnd.\n")
    assert bench_report("--check", doc).returncode == 1
    assert bench_report("--update", doc).returncode == 0
    text = doc.read_text()
    assert text.startswith("# Title\n\n") and text.endswith("\n\nEnd.\n") and "hand-made" not in text
    assert "| quad | phong | lut | off | 2 | 20.00 | 50.0 | 1.00 |" in text
    assert bench_report("--check", doc).returncode == 0
    record.write_text(json.dumps([bench_row("quad", "phong", 21.0)]))  # the record changes: the doc is stale
    r = bench_report("--check", doc)
    assert r.returncode == 1 and "21.00" in r.stderr


def test_bad_blocks_and_records_are_errors(tmp_path):
    doc = tmp_path / "doc.md"
    doc.write_text("<!-- bench-report: docs/bench/llvmpipe-2core.json -->\nno end\n")
    r = bench_report("--check", doc)
    assert r.returncode == 2 and "no <!-- /bench-report -->" in r.stderr
    doc.write_text(f"<!-- bench-report: {tmp_path / 'missing.json'} -->\n<!-- /bench-report -->\n")
    r = bench_report("--check", doc)
    assert r.returncode == 2 and "missing.json" in r.stderr
    odd = tmp_path / "odd.json"
    odd.write_text('{"something": "else"}')
    r = bench_report(odd)
    assert r.returncode == 2 and "not a record this script knows" in r.stderr


def gbench_run(name, real_time, **more):
    """A run as Google Benchmark's --benchmark_out writes it (ms)."""
    run = {"name": name, "run_name": name, "run_type": "iteration", "repetitions": 1, "repetition_index": 0,
           "threads": 1, "iterations": 1, "real_time": real_time, "cpu_time": real_time, "time_unit": "ms"}
    run.update(more)
    return run


def test_google_benchmark_labels_memory_and_context(tmp_path):
    context = {"date": "2026-12-18T09:00:00+00:00", "host_name": "vm", "num_cpus": 2, "mhz_per_cpu": 2096,
               "executable": "build/bench/mesh_load_benchmark", "cpu": "AMD EPYC", "commit": "abc1234",
               "command_line": "build/bench/mesh_load_benchmark --benchmark_filter=cycleshade",
               "renderer": "embree on the cpu backend"}
    record = tmp_path / "load.json"
    record.write_text(json.dumps({"context": context, "benchmarks": [
        gbench_run("assimp_plain/iterations:1", 6800.0, label="plain ReadFile", triangles=9999392.0,
                   max_rss_MiB=1554.5),
        gbench_run("cycleshade_import/iterations:1", 14900.0, triangles=9999392.0, max_rss_MiB=700.0,
                   mesh_bytes_per_triangle=24.04, index_bytes_per_triangle=12.0)]}))
    r = bench_report(record)
    assert r.returncode == 0, r.stderr
    for text in ("machine vm, AMD EPYC, 2 CPUs, 2096 MHz", "renderer embree on the cpu backend", "commit abc1234",
                 "command `build/bench/mesh_load_benchmark --benchmark_filter=cycleshade`",
                 "| benchmark | label | triangles | time | peak RSS | mesh kept a triangle | index B/triangle |",
                 # (the run settings Google Benchmark appends to a name are left out)
                 "| `assimp_plain` | plain ReadFile | 9,999,392 | 6.8 s | 1.63 GB |  |  |",
                 "| `cycleshade_import` |  | 9,999,392 | 14.9 s | 734 MB | 24.0 B | 12.0 |"):
        assert text in r.stdout, text
    unlabelled = tmp_path / "plain.json"
    unlabelled.write_text(json.dumps({"context": {}, "benchmarks": [gbench_run("BM_a", 2.0, triangles=10.0)]}))
    r = bench_report(unlabelled)
    assert r.returncode == 0, r.stderr
    assert "| triangles | time |" in r.stdout and "| label |" not in r.stdout
    assert "commit not recorded" in r.stdout and "renderer none (no rendering)" in r.stdout


def test_google_benchmark_field_lines_and_skipped_runs(tmp_path):
    record = tmp_path / "lines.json"
    record.write_text(json.dumps({"context": {}, "benchmarks": [
        gbench_run("trace/abc/min_time:1.000/real_time", 540.0, lines=10000.0, steps=833490.0,
                   steps_per_second=1543500.0, lines_per_second=18400.0),
        gbench_run("trace/motorbike/min_time:1.000/real_time", 0.0, error_occurred=True,
                   error_message="/data/motorbike/U_near_128x51x51.vtk is not here")]}))
    r = bench_report(record)
    assert r.returncode == 0, r.stderr
    for text in ("| lines | RK45 steps | time | steps/s | lines/s |",
                 "| 10,000 | 833,490 | 540 ms | 1.5 M | 18,400 |",
                 "| /data/motorbike/U_near_128x51x51.vtk is not here |"):
        assert text in r.stdout, text


def test_google_benchmark_repetitions_give_their_median_and_spread(tmp_path):
    def aggregate(run, kind, value, **more):
        return gbench_run(f"{run}_{kind}", value, run_name=run, run_type="aggregate", repetitions=5,
                          aggregate_name=kind, **more)
    a, b = "BM_frame/window:800/min_time:2.000", "BM_frame/window:1400/min_time:2.000"
    record = tmp_path / "frames.json"
    record.write_text(json.dumps({"context": {}, "benchmarks": [
        # (interleaved at random: written in the order they ran, shown in the program's)
        aggregate(b, "mean", 170.0, per_family_instance_index=1), aggregate(b, "median", 160.0, per_family_instance_index=1),
        aggregate(b, "cv", 0.125, per_family_instance_index=1),
        gbench_run(a, 111.0, label="800x600", repetitions=5), gbench_run(a, 131.0, label="800x600", repetitions=5),
        aggregate(a, "mean", 120.0, label="800x600"), aggregate(a, "median", 118.0, label="800x600"),
        aggregate(a, "stddev", 6.0, label="800x600"), aggregate(a, "cv", 0.05, aggregate_unit="percentage"),
        gbench_run("BM_once", 7.0, family_index=1)]}))
    r = bench_report(record)
    assert r.returncode == 0, r.stderr
    for text in ("repetitions 5 a benchmark: time is their median, spread their coefficient of variation",
                 "| benchmark | label | time | spread |", "| 800x600 | 118 ms | 5% |", "|  | 160 ms | 12% |"):
        assert text in r.stdout, text
    # neither the repetitions themselves nor the other aggregates are shown
    assert all(t not in r.stdout for t in ("111 ms", "131 ms", "120 ms", "170 ms"))
    assert "| `BM_once` |  | 7 ms |  |" in r.stdout  # one without repetitions, as it is
    assert r.stdout.index("118 ms") < r.stdout.index("160 ms") < r.stdout.index("7 ms")
    assert r.stdout.count("ms |") == 3  # one row a benchmark


def paraview_row(representation, preset, aa, ms):
    return {"representation": representation, "preset": preset, "aa": aa, "triangles": 1044480, "frames": 20,
            "ms_min": ms - 10, "ms_median": ms - 1, "ms_max": ms + 20, "ms_mean": ms}


def test_a_paraview_bench_record_reads(tmp_path):
    record = tmp_path / "pv.json"
    record.write_text(json.dumps({
        "kind": "paraview-bench", "cpu": "AMD EPYC", "cores": 2, "renderer": "llvmpipe (LLVM 15.0.6, 256 bits)",
        "paraview_version": "5.11", "commit": "abc1234", "date": "2026-12-18T09:00:00Z",
        "command_line": "pvpython scripts/paraview-bench.py 1024 20 --json pv.json", "view": [1400, 1100],
        "warmup": 2, "rows": [paraview_row("Surface", None, None, 250.0),
                              paraview_row("Cycle Shading", "phong", False, 200.0),
                              paraview_row("Cycle Shading", "default", False, 220.0),
                              paraview_row("Cycle Shading", "hatched", True, 360.0),
                              paraview_row("Surface", None, None, 255.0)]}))
    r = bench_report(record)
    assert r.returncode == 0, r.stderr
    for text in ("machine AMD EPYC, 2 cores", "renderer llvmpipe (LLVM 15.0.6, 256 bits)", "commit abc1234",
                 "date 2026-12-18T09:00:00Z", "ParaView 5.11", "view 1400x1100",
                 "command `pvpython scripts/paraview-bench.py 1024 20 --json pv.json`",
                 "| representation | preset | aa | triangles | frames | ms/frame | median ms | min ms | max ms | "
                 "x Surface | x plugin phong |",
                 "| ParaView Surface |  |  | 1,044,480 | 20 | 250.0 | 249.0 | 240.0 | 270.0 | 1.00 |  |",
                 "| Cycle Shading | phong | off | 1,044,480 | 20 | 200.0 | 199.0 | 190.0 | 220.0 | 0.80 | 1.00 |",
                 "| Cycle Shading | default | off | 1,044,480 | 20 | 220.0 | 219.0 | 210.0 | 240.0 | 0.88 | 1.10 |",
                 "| Cycle Shading | hatched | on | 1,044,480 | 20 | 360.0 | 359.0 | 350.0 | 380.0 | 1.44 | 1.80 |",
                 "| ParaView Surface |  |  | 1,044,480 | 20 | 255.0 | 254.0 | 245.0 | 275.0 | 1.02 |  |"):
        assert text in r.stdout, text


def test_cycleshade_bench_records_what_the_script_reads(tmp_path):
    exe = pathlib.Path(os.environ.get("CS_CYCLESHADE_EXE", ROOT / "build" / "apps" / "cycleshade" / "cycleshade"))
    if not exe.exists():
        pytest.skip(f"no cycleshade program at {exe}")
    record = tmp_path / "bench.json"
    r = subprocess.run([str(exe), "bench", "--backend", "cpu", "--scenario", "quad", "--size", "32x24", "--frames",
                        "3", "--warmup", "1", "--json", str(record)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    rows = json.loads(record.read_text())
    for row in rows:
        assert row["ms_min"] <= row["ms_median"] <= row["ms_max"]
        assert row["ms_min"] <= row["ms_per_frame"] * (1 + 1e-9) and row["ms_per_frame"] <= row["ms_max"] * (1 + 1e-9)
        assert row["commit"] and row["cpu"] and row["build_type"] and row["embree_version"] and row["tbb_version"]
        assert row["threads"] >= 1 and row["date"].endswith("Z")
        assert "bench" in row["command_line"] and "32x24" in row["command_line"]
    r = bench_report(record)
    assert r.returncode == 0, r.stderr
    assert "not recorded" not in r.stdout and "| median ms | min ms | max ms |" in r.stdout


def test_flow_vs_vtk_ratios_at_equal_error(tmp_path):
    def run(who, exp, setting, threads, ms, median, p95, short=0):
        names = {"cycleshade": "tol_exp:%d/seg_cells:%d", "vtkStreamTracer": "err_exp:%d/max_step_half_cells:%d"}
        return {"name": f"BM_{who}_rk45/{names[who] % (exp, setting)}/threads:{threads}/real_time",
                "run_type": "iteration", "real_time": ms, "time_unit": "ms", "median_end_error": median,
                "p95_end_error": p95, "short_lines": short, "compared_lines": 100 - short}
    # Ours: 1e-4 median in 10 ms, 1e-6 in 100 ms; VTK: 1e-4 in 100 ms, 1e-6 in 1000 ms and a
    # faster row that ends lines short (never on its front).
    rows = [run("cycleshade", 4, 0, 1, 10.0, 1e-4, 1e-3), run("cycleshade", 8, 0, 1, 100.0, 1e-6, 1e-5),
            run("vtkStreamTracer", 3, 1, 1, 100.0, 1e-4, 1e-3), run("vtkStreamTracer", 5, 1, 0, 1000.0, 1e-6, 1e-5),
            run("vtkStreamTracer", 6, 1, 1, 1.0, 1e-7, 1e-6, short=3)]
    record = tmp_path / "flow.json"
    record.write_text(json.dumps({"context": {}, "benchmarks": rows}))
    r = bench_report(record)
    assert r.returncode == 0, r.stderr
    assert "| median 1e-4 | 10.0x (10 / 100 ms) | not measured |" in r.stdout  # no 2-thread rows
    # A p95 of 1e-4 lies halfway in log(error) between 1e-3 and 1e-5 on both fronts: sqrt(10 * 100),
    # sqrt(100 * 1000); 1e-5 is a measured row.
    assert "| p95 1e-4 | 10.0x (32 / 316 ms) |" in r.stdout
    assert "| p95 1e-5 | 10.0x (100 / 1,000 ms) |" in r.stdout
    # 2e-6 is 0.85 of the way from 1e-4 to 1e-6 in log(error): 10 * 10^0.85 and 100 * 10^0.85 ms.
    assert "| median 2e-6 | 10.0x (71 / 707 ms) |" in r.stdout
    assert "| 1e-6 | 1,000 / 1.0e-06 / 1.0e-05 |" not in r.stdout  # the Sequential run is its own column
    assert "| 1e-5 |  |  |  | 1,000 / 1.0e-06 / 1.0e-05 |" in r.stdout
    assert "1 / 1.0e-07 / 1.0e-06 (3 short)" in r.stdout


def test_volume_vs_vtk_has_our_phong_as_the_control_row(tmp_path):
    runs = [gbench_run("vtk_gpu_mapper/dvr_phong/iterations:3/manual_time", 4000.0, label="vtkGPUVolumeRayCastMapper"),
            gbench_run("vtk_gpu_mapper/dvr_phong_jittered/iterations:3/manual_time", 5000.0),
            gbench_run("ours/dvr_phong/iterations:3/manual_time", 6000.0, label="llvmpipe"),
            gbench_run("ours/dvr_cycle/iterations:3/manual_time", 9000.0, label="llvmpipe"),
            gbench_run("ours/dvr_hatched/iterations:3/manual_time", 12000.0, label="llvmpipe")]
    record = tmp_path / "volumes.json"
    record.write_text(json.dumps({"context": {}, "benchmarks": runs}))
    r = bench_report(record)
    assert r.returncode == 0, r.stderr
    assert "renderer llvmpipe on our gl backend" in r.stdout
    assert "| dvr | 4 s | 5 s | 6 s | 9 s | 12 s | 1.20 | 1.50 | 2.00 |" in r.stdout
    assert "| iso |  |  |  |  |  |  |  |  |" in r.stdout  # a case not run: empty, not made up


def test_mesh_vs_vtk_ratios_a_model(tmp_path):
    runs = [gbench_run("vtk_mapper/car_phong/iterations:10/manual_time", 600.0, label="vtkPolyDataMapper, its Phong",
                       triangles=1143796),
            gbench_run("vtk_mapper/car_cycle/iterations:10/manual_time", 630.0, triangles=1143796),
            gbench_run("vtk_mapper/car_hatched/iterations:10/manual_time", 700.0, triangles=1143796),
            gbench_run("ours/car_phong/iterations:10/manual_time", 150.0, label="llvmpipe"),
            gbench_run("ours/car_cycle/iterations:10/manual_time", 180.0, label="llvmpipe"),
            gbench_run("ours/car_hatched/iterations:10/manual_time", 200.0, label="llvmpipe")]
    record = tmp_path / "meshes.json"
    record.write_text(json.dumps({"context": {}, "benchmarks": runs}))
    r = bench_report(record)
    assert r.returncode == 0, r.stderr
    assert "renderer llvmpipe on our gl backend" in r.stdout
    # 600 / 150, 630 / 180, 600 / 180
    assert "| car | 1,143,796 | 600 ms | 630 ms | 700 ms | 150 ms | 180 ms | 200 ms | 4.00 | 3.50 | 3.33 |" in r.stdout
    assert "| big |" not in r.stdout  # a model not run: no row made up
