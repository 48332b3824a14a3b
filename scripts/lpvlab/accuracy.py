"""The `accuracy` subcommand: regenerates docs/ACCURACY.md from scratch.

Runs, in order: the sweep configs/sweeps/accuracy.json (every scene with a committed reference x
every GI method), the report of it (charts into docs/accuracy/), the picks, and the stability
paths in configs/paths/; then writes docs/ACCURACY.md with the method table, the Pareto chart,
the stability table and the failure-case table. Methods the renderer does not have yet show up
as "pending" with the renderer's own message. Finished sweep points are cached under --work, so
a second run only renders what changed (a rebuilt renderer re-renders everything).
"""

import argparse
import datetime
import os
import time

from .errors import ToolkitError
from .pick import is_auto, pick_scene, point_error, point_time
from .sweep import load_results

FAILURE_SCENES = {
    "leak_wall": "thin wall (2 cm) between a lit and a dark room: light leaking",
    "offscreen_occluder": "sunlit red block just off screen: screen-space blind spot",
    "cascade_span": "48 m street: crosses every cascade border (seams)",
    "far_light": "24 m hall lit down its far half: range limit of the propagation",
    "open_plane": "sunlit plane alone: any indirect light is self-illumination (the reference has none)",
    "plane_wall": "red wall on sunlit ground: bleeding near the wall only",
    "street_canyon": "street between tall facades, one sunlit: inter-reflection over 8-15 m",
}


def add_arguments(parser):
    parser.add_argument("--sweep", default=os.path.join("configs", "sweeps", "accuracy.json"))
    parser.add_argument("--paths", default=os.path.join("configs", "paths"), help="stability path files")
    parser.add_argument("--binary", default=os.path.join("build", "lpv"))
    parser.add_argument("--work", default=os.path.join("out", "accuracy"), help="sweep results and cache")
    parser.add_argument("--doc", default=os.path.join("docs", "ACCURACY.md"))
    parser.add_argument("--figures", default=os.path.join("docs", "accuracy"), help="charts linked from --doc")
    # NRMSE, not HDR-FLIP, ranks the settings: FLIP rewards any light in a dark region, so a setting
    # with the wrong energy can win by it (docs/LPV_CALIBRATION.md). Picks: the cheapest setting
    # within 10 % of the best.
    parser.add_argument("--metric", default="full.nrmse")
    parser.add_argument("--margin", type=float, default=0.10)
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--scheduler", help="Dask scheduler for the sweep, tcp://HOST:PORT")
    parser.add_argument("--stability-frames", type=int, help="override the paths' frame counts")
    parser.add_argument("--table", action="store_true", help="print a table instead of JSON")


def _fmt(value, digits=3):
    if value is None:
        return "-"
    if isinstance(value, int) and not isinstance(value, bool):
        return str(value)
    return f"{value:.{digits}g}"


def _md(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    return "\n".join(lines + ["| " + " | ".join(str(c) for c in r) + " |" for r in rows])


def _methods(points):
    """The methods of the points in the order they first appear: the sweep file's order."""
    return list(dict.fromkeys(p["method"] for p in points))


def _best(points, metric):
    usable = [p for p in points if p["status"] == "ok" and point_error(p, metric) is not None]
    return min(usable, key=lambda p: point_error(p, metric)) if usable else None


def _pending(points):
    messages = sorted({p["message"] for p in points if p["status"] != "ok" and p["message"]})
    return "pending: " + (messages[0] if messages else "no successful point")


def method_table(by_scene, metric):
    rows = []
    for scene, points in by_scene.items():
        for method in _methods(points):
            mine = [p for p in points if p["method"] == method]
            ok = [p for p in mine if p["status"] == "ok"]
            best_full = _best(mine, "full.hdr_flip")
            best_ind = _best(mine, "indirect.hdr_flip")
            if not ok:
                rows.append([scene, method, f"0/{len(mine)}", _pending(mine), "", "", "", ""])
                continue
            fastest = min(ok, key=point_time)
            rows.append([scene, method, f"{len(ok)}/{len(mine)}",
                         f"{_fmt(point_error(best_full, 'full.hdr_flip'))} ({best_full['label']}, "
                         f"{_fmt(point_time(best_full))} ms)" if best_full else "-",
                         _fmt((best_full.get("full") or {}).get("relmse")) if best_full else "-",
                         f"{_fmt(point_error(best_ind, 'indirect.hdr_flip'))} ({best_ind['label']})" if best_ind
                         else "- (no indirect AOV)",
                         f"{_fmt(point_time(fastest))}",
                         f"{_fmt(point_error(fastest, metric))}"])
    return _md(["scene", "method", "points ok", "best full HDR-FLIP (setting, GPU ms)", "its full relMSE",
                "best indirect HDR-FLIP", "fastest GPU ms", f"fastest's {metric}"], rows)


def _default_point(points):
    """The point that runs the method as shipped: its 'default' label, else lpv.mode=auto (the default
    mode), else None."""
    for p in points:
        if p["status"] == "ok" and p.get("label") == "default":
            return p
    return next((p for p in points if p["status"] == "ok" and is_auto(p)), None)


def closer_than(value, floor):
    """'yes' when an error is lower than the floor's (to three decimals), 'tie' when equal, else 'no'."""
    if value is None or floor is None:
        return "-"
    value, floor = round(value, 3), round(floor, 3)
    return "yes" if value < floor else "tie" if value == floor else "no"


def calibration_table(by_scene):
    """Per scene and method, at the shipped settings: the indirect light's energy and NRMSE against
    all bounces and the first alone, the indirect light over the direct, and whether the full image
    is closer to the reference than gi.method=none by NRMSE and by HDR-FLIP."""
    rows = []
    for scene, points in by_scene.items():
        floor = _default_point([p for p in points if p["method"] == "none"])
        for method in _methods(points):
            if method == "none":
                continue
            point = _default_point([p for p in points if p["method"] == method])
            if point is None:
                rows.append([scene, method, "-", "-", "-", "-", "-", "-"])
                continue
            ind, one, full = point.get("indirect") or {}, point.get("one_bounce") or {}, point.get("full") or {}
            floor_full = (floor or {}).get("full") or {}
            rows.append([scene, method,
                         f"{_fmt(ind.get('energy_ratio'))} ({_fmt(one.get('energy_ratio'))})",
                         f"{_fmt(ind.get('nrmse'))} ({_fmt(one.get('nrmse'))})",
                         f"{_fmt(ind.get('of_direct'))} ({_fmt(ind.get('reference_of_direct'))})",
                         f"{_fmt(full.get('nrmse'))} ({_fmt(floor_full.get('nrmse'))})",
                         f"{_fmt(full.get('hdr_flip'))} ({_fmt(floor_full.get('hdr_flip'))})",
                         f"{closer_than(full.get('nrmse'), floor_full.get('nrmse'))} / "
                         f"{closer_than(full.get('hdr_flip'), floor_full.get('hdr_flip'))}"])
    return _md(["scene", "method (shipped settings)", "indirect energy (1st bounce)", "indirect NRMSE (1st bounce)",
                "indirect / direct (reference)", "full NRMSE (none)", "full HDR-FLIP (none)",
                "closer than none by NRMSE / FLIP"], rows)


def auto_summary(chose):
    """What lpv.mode=auto chose, in a few words: cascades, cell sizes, iterations."""
    cascades = chose.get("cascades") if isinstance(chose, dict) else None
    if not isinstance(cascades, list) or not cascades:
        return str(chose)
    cells = "/".join(f"{c.get('cell_size', 0):.3g}" for c in cascades)
    steps = "/".join(str(c.get("iterations", "?")) for c in cascades)
    return (f"{len(cascades)} cascade{'s' if len(cascades) > 1 else ''} of {chose.get('cells', '?')}^3, "
            f"cells {cells} m, {steps} steps")


def pick_table(by_scene, metric, margin):
    rows = []
    for scene, points in by_scene.items():
        picked = pick_scene(points, metric, margin, 0.0)
        if picked is None:
            rows.append([scene, "-", "-", "-", "-"])
            continue
        auto = "; ".join(f"{_fmt(a['error'])} at {_fmt(a['frame_gpu_ms'])} ms "
                         f"({'within' if a['within_margin'] else 'outside'} the margin)"
                         + (f"; chose {auto_summary(a['auto_chose'])}" if "auto_chose" in a else "")
                         for a in picked["auto"]) or "no auto point"
        pick = picked["pick"]
        rows.append([scene, f"{pick['method']}, {pick['label']}", f"{_fmt(pick['error'])} at "
                     f"{_fmt(pick['frame_gpu_ms'])} ms", f"{_fmt(picked['best']['error'])} "
                     f"({picked['best']['method']}, {picked['best']['label']})", auto])
    return _md(["scene", f"pick (cheapest within {margin:.0%} of the best)", f"its {metric}", "best", "lpv.mode=auto"],
               rows)


def failure_table(by_scene, metric):
    rows = []
    for scene, text in FAILURE_SCENES.items():
        points = by_scene.get(scene)
        if not points:
            rows.append([scene, text, "-", "not in the sweep", "", ""])
            continue
        for k, method in enumerate(_methods(points)):
            text = FAILURE_SCENES[scene] if k == 0 else ""
            mine = [p for p in points if p["method"] == method]
            best = _best(mine, metric)
            if best is None:
                rows.append([scene, text, method, _pending(mine), "", ""])
                continue
            regions = best.get("regions") or {}
            ok = [p for p in mine if p["status"] == "ok" and p.get("regions")]
            # The best setting's value, and the range over all the method's settings: a failure such
            # as leaking shows in some settings (coarse cells, no occlusion) and not in the best one.
            def spread(name):
                if len(ok) < 2:
                    return ""
                values = [p["regions"]["test"][name] for p in ok]
                return f" (settings: {_fmt(min(values))} to {_fmt(max(values))})"

            region_text = "; ".join(
                f"{name}: {_fmt(value)} vs {_fmt(regions.get('reference', {}).get(name))}{spread(name)}"
                for name, value in (regions.get("test") or {}).items()) or "-"
            rows.append([scene, text, method, f"{_fmt(point_error(best, 'full.hdr_flip'))} / "
                         f"{_fmt((best.get('full') or {}).get('relmse'))}",
                         _fmt(point_error(best, "indirect.hdr_flip")) if best.get("indirect") else "- (no AOV)",
                         region_text])
    return _md(["scene", "what fails", "method", "full HDR-FLIP / relMSE (best setting)", "indirect HDR-FLIP",
                "mean luminance in region: best setting vs reference (range over settings)"], rows)


def stability_table(report):
    rows = []
    for name, entry in report["paths"].items():
        for variant, r in entry["variants"].items():
            if r["status"] != "ok":
                rows.append([name, variant, f"pending: {r['message']}", "", "", "", ""])
                continue
            cells = []
            for image in ("indirect", "full"):
                s = r["images"].get(image)
                cells += (["-", "-"] if s is None else
                          [f"{_fmt(s['diff_p50'])} / {_fmt(s['diff_p95'])} ({_fmt(s['diff_p95_rel'])})",
                           f"{_fmt(s['flip_mean'])} / {_fmt(s['flip_max'])}"])
            rows.append([name, variant] + cells + [_fmt(r["mean_luminance_full"])])
    return _md(["path", "variant", "indirect: abs. diff p50 / p95 (p95 / mean)", "indirect: FLIP mean / max",
                "full: abs. diff p50 / p95 (p95 / mean)", "full: FLIP mean / max", "mean luminance (full)"], rows)


def noise_table(floors):
    rows = [[scene, _fmt((f or {}).get("spp")), _fmt(((f or {}).get("full") or {}).get("hdr_flip")),
             _fmt(((f or {}).get("full") or {}).get("relmse")), _fmt(((f or {}).get("indirect") or {}).get("hdr_flip")),
             _fmt(((f or {}).get("indirect") or {}).get("relmse"))] for scene, f in floors.items()]
    return _md(["scene", "spp", "full HDR-FLIP", "full relMSE", "indirect HDR-FLIP", "indirect relMSE"], rows)


def run_accuracy(args):
    from . import report as report_module
    from . import stability, sweep

    t0 = time.perf_counter()
    timings = {}
    sweep_args = argparse.Namespace(sweep=args.sweep, out=os.path.join(args.work, "sweep"), binary=args.binary,
                                    jobs=args.jobs, scheduler=args.scheduler, cache=None, no_cache=False)
    summary = sweep.run_sweep(sweep_args)
    timings["sweep"] = time.perf_counter() - t0
    results = load_results(summary["results_json"])
    t1 = time.perf_counter()
    report_args = argparse.Namespace(results=[summary["results_json"]], out=args.figures, metric=args.metric,
                                     margin=args.margin, budgets_ms=None, targets=None,
                                     title="Speed against accuracy: sweep report")
    report_module.run_report(report_args)
    timings["report"] = time.perf_counter() - t1
    t2 = time.perf_counter()
    stability_args = argparse.Namespace(paths=[args.paths], binary=args.binary, out=os.path.join(args.work, "stability"),
                                        frames=args.stability_frames, size=None, keep_frames=False)
    stable = stability.run_stability(stability_args)
    timings["stability"] = time.perf_counter() - t2
    if stable.get("renderer_sha256") != results.get("renderer", {}).get("sha256"):
        raise ToolkitError(f"{args.binary} changed between the sweep and the stability paths; run it again")
    timings["total"] = time.perf_counter() - t0

    by_scene = {}
    for p in results["points"]:
        by_scene.setdefault(p["scene"], []).append(p)
    if not by_scene:
        raise ToolkitError(f"{args.sweep}: the sweep has no points")
    figures = os.path.relpath(args.figures, os.path.dirname(os.path.abspath(args.doc)) or ".")
    renderer = results.get("renderer", {})
    device = next((p["stats"]["device"] for p in results["points"] if p.get("stats")), "unknown device")
    lines = [
        "# Accuracy: speed against error of every GI method",
        "",
        "Generated by `scripts/lpvlab.sh accuracy` (do not edit by hand). That one command renders the sweep",
        f"`{results['sweep']['path']}` (cached per point under `{args.work}/`), the report (charts in",
        f"`{args.figures}/`), the picks and the stability paths in `{args.paths}/`, and rewrites this file.",
        f"This run took {timings['total']:.0f} s "
        + ("from an empty cache" if summary["cached"] == 0 else
           f"with {summary['cached']} of {summary['points']} points from the cache (an empty cache renders all, "
           f"about {timings['sweep'] / max(summary['rendered'], 1):.1f} s each here)")
        + f": sweep of {summary['points']} points {timings['sweep']:.0f} s, report {timings['report']:.0f} s, "
        f"stability {timings['stability']:.0f} s, on {device}, {os.cpu_count()} CPU cores; renderer sha256 "
        f"{renderer.get('sha256', '?')[:12]}, {datetime.date.today().isoformat()}.",
        "",
        "Errors are against the committed path-traced references in `tests/data/references/` (Mitsuba 3,",
        "320x240, see docs/REFERENCE.md); times are median GPU frame times on lavapipe, one point at a time.",
        "HDR-FLIP: 0 = identical, 1 = maximal; relMSE as in docs/REFERENCE.md. 'Indirect' scores the renderer's",
        "indirect AOV against reference full - direct; where the renderer has no such AOV yet it is marked.",
        "",
        "## Calibration: energy and error of the indirect light",
        "",
        "Each method at its shipped settings (the LPV in auto mode). Energy = mean of the indirect AOV over",
        "the reference's full - direct, in brackets over its first bounce alone (one_bounce - direct: all a",
        "one-bounce method can have); NRMSE = RMSE over the reference's mean; indirect / direct = mean",
        "indirect AOV over the reference's mean direct light (in brackets the reference's own), defined also",
        "where the reference has no indirect light at all (open_plane). A method is closer than `none` when",
        "its full image's error is lower (to three decimals; 'tie' when equal). docs/LPV_CALIBRATION.md",
        "explains the LPV's numbers.",
        "",
        calibration_table(by_scene),
        "",
        "## Methods",
        "",
        method_table(by_scene, args.metric),
        "",
        "## Error against frame time",
        "",
        f"One point per setting, coloured by method, Pareto front in black ({args.metric}; dashed: the",
        "reference's own noise floor, below which no score means anything).",
        "",
        f"![Pareto chart]({figures}/pareto.png)",
        "",
        f"Per-pass times: ![passes]({figures}/passes.png). Image grids, equal-time and equal-error tables for",
        f"every scene: [{figures}/report.md]({figures}/report.md).",
        "",
        "## Picks: the least model each scene needs",
        "",
        pick_table(by_scene, args.metric, args.margin),
        "",
        "## Failure cases",
        "",
        failure_table(by_scene, args.metric),
        "",
        "## Temporal stability",
        "",
        "Frame-to-frame change along the paths in configs/paths/ (each frame a separate renderer run):",
        "percentiles of |Y_t - Y_(t-1)| over all pixels (linear luminance; in brackets divided by the mean",
        "luminance of the full frame) and frame-to-frame HDR-FLIP, of the indirect AOV and of the full frame.",
        "A static camera must give exactly 0. The 'none' variant shows what the direct light alone does",
        "(shadow-map texels, parallax): the LPV's own flicker is the excess of 'lpv' over 'none'.",
        "",
        stability_table(stable),
        "",
        "## Reference noise floor",
        "",
        "Second seed scored against the committed reference (same spp).",
        "",
        noise_table(results.get("noise_floor", {})),
        "",
    ]
    os.makedirs(os.path.dirname(os.path.abspath(args.doc)), exist_ok=True)
    with open(args.doc, "w", encoding="utf-8") as f:
        f.write("\n".join(lines))
    return {"doc": args.doc, "figures": args.figures, "timings_s": timings, "points": summary["points"],
            "rendered": summary["rendered"], "failed": summary["failed"]}


def format_table(report):
    t = report["timings_s"]
    return (f"wrote {report['doc']} and {report['figures']}/ in {t['total']:.0f} s "
            f"(sweep {t['sweep']:.0f} s, report {t['report']:.0f} s, stability {t['stability']:.0f} s); "
            f"{report['points']} points, {report['rendered']} rendered, {report['failed']} failed")
