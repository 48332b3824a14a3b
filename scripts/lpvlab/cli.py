"""Command line: python -m lpvlab {compare,reference,noise-floor,sweep,report,pick,stability,accuracy} ...

JSON on stdout, or a table with --table; progress bars on stderr.
"""

import argparse
import json
import sys

from . import compare
from .errors import ToolkitError


def _json_default(value):
    # numpy scalars and arrays end up in reports; plain floats/lists are what JSON wants.
    if hasattr(value, "tolist"):
        return value.tolist()
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")


def _print_report(report, table_formatter, as_table):
    if as_table and table_formatter is not None:
        print(table_formatter(report))
    else:
        print(json.dumps(report, indent=2, default=_json_default))


def _cmd_compare(args):
    report = compare.run_compare(args.test, args.ref, args.test_indirect, args.ref_direct, args.error_map)
    _print_report(report, compare.format_table, args.table)


def _cmd_reference(args):
    from . import reference  # imports Mitsuba, which is slow to load: only when asked for

    report = reference.run_reference(args)
    _print_report(report, reference.format_table, args.table)


def _cmd_noise_floor(args):
    from . import references

    _print_report(references.run_noise_floor(args), references.format_noise_floor_table, args.table)


def _cmd_sweep(args):
    from . import sweep

    _print_report(sweep.run_sweep(args), sweep.format_table, args.table)


def _cmd_report(args):
    from . import report

    _print_report(report.run_report(args), report.format_table, args.table)


def _cmd_pick(args):
    from . import pick

    _print_report(pick.run_pick(args), pick.format_table, args.table)


def _cmd_stability(args):
    from . import stability

    _print_report(stability.run_stability(args), stability.format_table, args.table)


def _cmd_accuracy(args):
    from . import accuracy

    _print_report(accuracy.run_accuracy(args), accuracy.format_table, args.table)


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        # argparse prints usage plus the message; keep it to the one line the toolkit promises.
        print(f"lpvlab: error: {message}", file=sys.stderr)
        sys.exit(1)


def build_parser():
    parser = _Parser(prog="lpvlab", description="Accuracy toolkit: metrics, EXR I/O, Mitsuba references.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    p = sub.add_parser("compare", help="score a renderer image against a reference")
    compare.add_arguments(p)
    p.set_defaults(func=_cmd_compare)
    p = sub.add_parser("reference", help="render a Mitsuba 3 reference of a glTF scene")
    add_reference_arguments(p)
    p.set_defaults(func=_cmd_reference)
    from . import references

    p = sub.add_parser("noise-floor", help="score a second-seed render against a reference (its noise floor)")
    references.add_noise_floor_arguments(p)
    p.set_defaults(func=_cmd_noise_floor)
    from . import accuracy, pick, report, stability, sweep

    for name, module, func, text in (
            ("sweep", sweep, _cmd_sweep, "render and score a grid of settings x GI methods (configs/sweeps/)"),
            ("report", report, _cmd_report, "charts, tables and image grids from sweep results"),
            ("pick", pick, _cmd_pick, "per scene, the cheapest setting within a margin of the best error"),
            ("stability", stability, _cmd_stability, "frame-to-frame stability along camera/light paths"),
            ("accuracy", accuracy, _cmd_accuracy, "regenerate docs/ACCURACY.md (sweep, report, pick, stability)")):
        p = sub.add_parser(name, help=text)
        module.add_arguments(p)
        p.set_defaults(func=func)
    return parser


def add_reference_arguments(parser):
    parser.add_argument("--scene", required=True, help="glTF (.gltf or .glb) scene")
    parser.add_argument("--width", type=int, default=320)
    parser.add_argument("--height", type=int, default=240)
    parser.add_argument("--spp", type=int, default=256, help="samples per pixel of each image")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--camera-json", help="renderer stats JSON with the camera (and lights) it used")
    parser.add_argument("--out", required=True, help="output folder")
    parser.add_argument("--max-bounces-full", type=int, default=64,
                        help="path depth used for the 'all bounces' image (Mitsuba max_depth)")
    parser.add_argument("--pass-spp", type=int, default=16, help="samples per render pass (progress granularity)")
    parser.add_argument("--images", default="direct,one_bounce,full",
                        help="comma-separated subset of direct,one_bounce,full")
    parser.add_argument("--integrator", choices=["auto", "path", "volpath"], default="auto",
                        help="auto: volpath when a material is alpha-masked (see reference.py), else path")
    parser.add_argument("--pixel-type", choices=["float", "half"], default="float",
                        help="EXR pixel type (half: committed references, half the size)")
    parser.add_argument("--keep-meshes", action=argparse.BooleanOptionalAction, default=True,
                        help="keep the PLY files Mitsuba read in OUT/meshes (--no-keep-meshes deletes them)")
    parser.add_argument("--environment", help="lat-long EXR environment light, as the renderer's ambient.environment "
                                              "(added to full.exr only; see reference.py)")
    parser.add_argument("--environment-scale", type=float, default=1.0,
                        help="radiance scale of --environment (the renderer's ambient.intensity)")
    parser.add_argument("--table", action="store_true", help="print a table instead of JSON")


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        args.func(args)
    except ToolkitError as exc:
        print(f"lpvlab: error: {exc}", file=sys.stderr)
        return 1
    return 0
