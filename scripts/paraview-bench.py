# Frame times in ParaView with the Cycle Shading plugin against ParaView's own surface
# shading (docs/benchmarks.md): a sphere of about 2 x RES^2 triangles, turned a little
# every frame, drawn by each representation in turn after two untimed frames. The plugin's
# own 'phong' preset is the control for what the plugin costs beside its pattern;
# ParaView's own again at the end shows how much the machine drifted during the run.
#   PV_PLUGIN_PATH=build/paraview-plugins/CycleShading xvfb-run -a pvpython \
#       scripts/paraview-bench.py [RES] [FRAMES] [--json FILE]
# Each frame is timed on its own: Render() and the render window's WaitForCompletion()
# (a glFinish), so that a frame's time is its drawing's, as `cycleshade bench` times gl.
import argparse
import datetime
import json
import os
import re
import shlex
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cycleshade_paraview import *  # noqa: E402,F403
import paraview.simple as pv  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# 1400x1100 as `cycleshade bench`; five untimed frames a row (with two, the first row of a
# run came out 1.5x its repeat at the end: ParaView's first frames do more than later ones).
WIDTH, HEIGHT, WARMUP = 1400, 1100, 5
# (representation, preset, pattern anti-aliasing); ParaView's Surface takes neither.
ROWS = [('Surface', None, None),
        ('Cycle Shading', 'phong', 0),
        ('Cycle Shading', 'default', 0),
        ('Cycle Shading', 'default', 1),
        ('Cycle Shading', 'hatched', 1),
        ('Surface', None, None)]


def cpu_model():
    try:
        with open('/proc/cpuinfo') as f:
            for line in f:
                if line.startswith('model name'):
                    return line.split(':', 1)[1].strip()
    except OSError:
        pass
    return None


def commit():
    try:
        r = subprocess.run(['git', '-C', ROOT, 'describe', '--always', '--dirty'], capture_output=True, text=True,
                           timeout=10)
        return r.stdout.strip() if r.returncode == 0 and r.stdout.strip() else 'unknown'
    except (OSError, subprocess.SubprocessError):
        return 'unknown'


def gl_renderer(window):
    """GL_RENDERER as VTK reports it (after a first render), or None."""
    try:
        m = re.search(r'OpenGL renderer string:\s*(.+)', window.ReportCapabilities())
        return m.group(1).strip() if m else None
    except AttributeError:
        return None


def paraview_version():
    """'5.11.0' from 'paraview version 5.11.0'; else major.minor."""
    m = re.search(r'\d+\.\d+(\.\d+)?', pv.GetParaViewSourceVersion())
    if m:
        return m.group(0)
    v = pv.GetParaViewVersion()
    return '%d.%d' % (v.major, v.minor)


def main():
    parser = argparse.ArgumentParser(description='ParaView frame times with the Cycle Shading plugin')
    parser.add_argument('res', nargs='?', type=int, default=1024, help='sphere resolution (about 2 RES^2 triangles)')
    parser.add_argument('frames', nargs='?', type=int, default=30, help='timed frames a row')
    parser.add_argument('--json', help='write the record here (docs/bench/NAME.json)')
    args = parser.parse_args()
    date = datetime.datetime.now(datetime.timezone.utc).strftime('%Y-%m-%dT%H:%M:%SZ')

    source = Sphere(Radius=1.0, ThetaResolution=args.res, PhiResolution=args.res // 2)
    view = make_view(WIDTH, HEIGHT)
    display = show_shaded(source, view, 'plugin:default')
    set_camera(view, [0.0, 0.0, 3.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], 40.0)
    triangles = source.GetDataInformation().GetNumberOfCells()
    window = view.GetRenderWindow()
    camera = GetActiveCamera()

    rows = []
    print('| representation | preset | aa | triangles | ms/frame | median ms | min ms | max ms |')
    print('|---|---|---|---:|---:|---:|---:|---:|')
    for representation, preset, aa in ROWS:
        display.SetRepresentationType(representation)
        if preset is not None:  # each row sets both, so that no row inherits the last one's
            display.CycleShadingPreset = preset
            display.CyclePatternAntiAliasing = aa
        for _ in range(WARMUP):  # turned as the timed frames are
            camera.Azimuth(1.0)
            Render(view)
        window.WaitForCompletion()
        ms = []
        for _ in range(args.frames):
            camera.Azimuth(1.0)
            start = time.perf_counter()
            Render(view)
            window.WaitForCompletion()
            ms.append(1000.0 * (time.perf_counter() - start))
        row = {'representation': representation, 'preset': preset, 'aa': None if aa is None else bool(aa),
               'triangles': triangles, 'frames': args.frames, 'ms_min': min(ms), 'ms_median': statistics.median(ms),
               'ms_max': max(ms), 'ms_mean': statistics.fmean(ms)}
        rows.append(row)
        print('| %s | %s | %s | %d | %.1f | %.1f | %.1f | %.1f |' % (
            representation, preset or '', '' if aa is None else ('on' if aa else 'off'), triangles, row['ms_mean'],
            row['ms_median'], row['ms_min'], row['ms_max']))

    if args.json:
        record = {'kind': 'paraview-bench', 'cpu': cpu_model(), 'cores': os.cpu_count(),
                  'renderer': gl_renderer(window), 'paraview_version': paraview_version(), 'commit': commit(),
                  'date': date, 'command_line': shlex.join(['pvpython'] + sys.argv),
                  'view': [WIDTH, HEIGHT], 'warmup': WARMUP, 'rows': rows}
        with open(args.json, 'w') as f:
            json.dump(record, f, indent=2)
            f.write('\n')
        print(args.json)


main()
