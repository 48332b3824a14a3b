"""The `pick` subcommand: per scene, the cheapest setting whose error is within a margin of the best.

"So that a scene gets no more model than it needs": among the sweep's successful points of a
scene, find the lowest error E_best (of --metric), keep the points with
E <= E_best * (1 + margin) (and, with --margin-abs, also those within E_best + margin_abs),
and pick the one with the lowest frame time. When the sweep has points rendered with
lpv.mode=auto, each is compared with the pick: its error, its time, whether it is within the
margin, and what auto chose (the stats JSON's "lpv" object, when the renderer writes one).
"""

import math

from .errors import ToolkitError
from .sweep import load_results

METRIC_CHOICES = [f"{part}.{m}" for part in ("full", "indirect")
                  for m in ("hdr_flip", "ldr_flip", "relmse", "rmse", "ssim")]


def add_arguments(parser):
    parser.add_argument("results", nargs="+", help="sweep results.json files (or their folders)")
    parser.add_argument("--metric", default="full.hdr_flip", choices=METRIC_CHOICES,
                        help="error to minimise (ssim is turned into 1 - ssim)")
    parser.add_argument("--margin", type=float, default=0.05,
                        help="relative margin over the best error (0.05 = within 5 %%)")
    parser.add_argument("--margin-abs", type=float, default=0.0, help="absolute margin added to the relative one")
    parser.add_argument("--table", action="store_true", help="print a table instead of JSON")


def point_error(point, metric):
    """The point's error for 'part.metric' (1 - SSIM for ssim), or None when it has none."""
    part, name = metric.split(".")
    scores = point.get(part) or {}
    value = scores.get(name)
    if value is None or not isinstance(value, (int, float)) or not math.isfinite(value):
        return None
    return 1.0 - value if name == "ssim" else float(value)


def point_time(point):
    value = (point.get("stats") or {}).get("frame_gpu_ms")
    return float(value) if isinstance(value, (int, float)) and math.isfinite(value) else None


def is_auto(point):
    return point.get("settings", {}).get("lpv.mode") == "auto"


def pick_scene(points, metric, margin, margin_abs):
    scored = [p for p in points if p.get("status") == "ok" and point_error(p, metric) is not None
              and point_time(p) is not None]
    if not scored:
        return None
    best = min(scored, key=lambda p: (point_error(p, metric), point_time(p)))
    best_error = point_error(best, metric)
    limit = best_error * (1.0 + margin) + margin_abs
    within = [p for p in scored if point_error(p, metric) <= limit]
    chosen = min(within, key=lambda p: (point_time(p), point_error(p, metric)))

    def brief(p):
        return {"id": p["id"], "method": p["method"], "label": p["label"], "settings": p.get("settings", {}),
                "error": point_error(p, metric), "frame_gpu_ms": point_time(p)}

    result = {"points": len(scored), "best": brief(best), "limit": limit, "within_margin": len(within),
              "pick": brief(chosen), "speedup_over_best": point_time(best) / max(point_time(chosen), 1e-9)}
    autos = []
    for p in scored:
        if is_auto(p):
            entry = brief(p)
            entry["within_margin"] = point_error(p, metric) <= limit
            entry["time_vs_pick"] = point_time(p) / max(point_time(chosen), 1e-9)
            entry["error_vs_best"] = point_error(p, metric) / best_error if best_error > 0 else None
            if "lpv" in (p.get("stats") or {}):
                entry["auto_chose"] = p["stats"]["lpv"]
            autos.append(entry)
    result["auto"] = autos
    return result


def run_pick(args):
    if not math.isfinite(args.margin) or args.margin < 0 or not math.isfinite(args.margin_abs) or args.margin_abs < 0:
        raise ToolkitError("--margin and --margin-abs must be non-negative numbers")
    by_scene = {}
    for path in args.results:
        for point in load_results(path)["points"]:
            by_scene.setdefault(point["scene"], []).append(point)
    scenes = {}
    for scene, points in by_scene.items():
        picked = pick_scene(points, args.metric, args.margin, args.margin_abs)
        scenes[scene] = picked if picked is not None else {"points": 0, "note": f"no successful point with {args.metric}"}
    return {"metric": args.metric, "margin": args.margin, "margin_abs": args.margin_abs, "scenes": scenes}


def format_table(report):
    lines = [f"metric {report['metric']}, margin {report['margin']:.3g} (+{report['margin_abs']:.3g})",
             f"{'scene':<20}{'pick':<34}{'error':>10}{'ms':>9}{'best error':>12}{'best ms':>9}  auto"]
    for scene, r in report["scenes"].items():
        if not r.get("points"):
            lines.append(f"{scene:<20}{r.get('note', '')}")
            continue
        pick, best = r["pick"], r["best"]
        auto = "; ".join(f"{a['error']:.4g} @ {a['frame_gpu_ms']:.3g} ms ({'within' if a['within_margin'] else 'outside'})"
                         for a in r["auto"]) or "-"
        lines.append(f"{scene:<20}{(pick['method'] + ' ' + pick['label'])[:33]:<34}{pick['error']:>10.4g}"
                     f"{pick['frame_gpu_ms']:>9.3g}{best['error']:>12.4g}{best['frame_gpu_ms']:>9.3g}  {auto}")
    return "\n".join(lines)
