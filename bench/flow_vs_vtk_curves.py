#!/usr/bin/env python3
"""The time-against-error curves of bench/flow_vs_vtk_benchmark and the speed ratios at equal
median and p95 end-point error (docs/benchmarks.md, "Streamlines against VTK's vtkStreamTracer"):
    bench/flow_vs_vtk_curves.py docs/bench/flow-vs-vtk-2core.json
For each tracer only the rows faster than every row of smaller error are kept (its front);
the time at an error is interpolated linearly in log(time) against log(error) between them."""
import json, math, sys, re
d = json.load(open(sys.argv[1]))
rows = []
for b in d['benchmarks']:
    if b.get('run_type') == 'aggregate': continue
    m = re.match(r'BM_(\w+?)_rk45/(\w+):(\d+)/(\w+):(\d+)/threads:(\d+)', b['name'])
    who, _, a, _, s, th = m.groups()
    rows.append(dict(who=who, a=int(a), s=int(s), th=int(th), ms=b['real_time'], med=b['median_end_error'],
                     p95=b['p95_end_error'], short=b['short_lines'], n=b['compared_lines'], label=b.get('label', ''),
                     steps=b['steps_per_s']))
def front(pts, key):
    pts = sorted((p for p in pts if p['short'] == 0 and p[key] > 0), key=lambda p: (p[key], p['ms']))
    out = []
    for p in pts:  # keep a point if it is faster than every point of smaller error
        if not out or p['ms'] < out[-1]['ms']: out.append(p)
    return out
def time_at(fr, key, e):
    if not fr or e < fr[0][key]: return None  # never reaches it
    for p, q in zip(fr, fr[1:]):
        if p[key] <= e <= q[key]:
            t = (math.log(e) - math.log(p[key])) / (math.log(q[key]) - math.log(p[key]))
            return math.exp(math.log(p['ms']) + t * (math.log(q['ms']) - math.log(p['ms'])))
    return fr[-1]['ms']  # looser than any row: its fastest (the front's last) meets it
print('| tracer | setting | threads | ms | median | p95 | steps/s | short |')
for r in rows:
    if r['who'] == 'cycleshade':
        seg = 'D/100' if r['s'] == 0 else f"{r['s']} cell" + ('s' if r['s'] > 1 else '')
        st = f"tol 1e-{r['a']} D, segment {seg}"
    else:
        st = f"MaxError 1e-{r['a']}, max step {r['s']/2:g} cell"
    th = r['th'] if r['th'] else '1 (Sequential)'
    print(f"| {r['who']} | {st} | {th} | {r['ms']:,.0f} | {r['med']:.2g} | {r['p95']:.2g} | {r['steps']/1e6:.2f} M | {r['short']:.0f} |")
for label, ours_th, vtk_th in (('1 thread each', [1], [0, 1]), ('2 threads each', [2], [2])):
    ours = [r for r in rows if r['who'] == 'cycleshade' and r['th'] in ours_th]
    vtk = [r for r in rows if r['who'] == 'vtkStreamTracer' and r['th'] in vtk_th]
    for key in ('med', 'p95'):
        fo, fv = front(ours, key), front(vtk, key)
        print(label, key, 'ours front', [(f"{p[key]:.2g}", round(p['ms'])) for p in fo])
        print(label, key, 'vtk front', [(f"{p[key]:.2g}", round(p['ms'])) for p in fv])
        for e in (1e-4, 1e-5, 2e-6):
            a, b = time_at(fo, key, e), time_at(fv, key, e)
            print(f"  {label} {key}={e:g}: ours {a and round(a)} ms, vtk {b and round(b)} ms, ratio {b/a if a and b else None}")
