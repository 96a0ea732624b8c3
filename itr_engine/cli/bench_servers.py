"""The benchmarks of servers and nodes (``itr bench fleet|isolation|memory|ros|serve``): each
a ``_run_NAME`` that measures and a ``_show_NAME`` that prints, registered by ``cli/bench.py``."""

from __future__ import annotations

import argparse
from typing import Any, TextIO

__all__: list[str] = []


def _run_fleet(args: argparse.Namespace) -> dict[str, Any]:
    from ..bench.fleet import bench_fleet

    return bench_fleet(servers=args.servers, robots=args.robots, chaos=args.chaos, redis=args.redis,
                         think=args.think)


def _show_fleet(report: dict[str, Any], args: argparse.Namespace, out: TextIO) -> int:
    lat = report["turn_latency_ms"]
    print(f"{report['robots']} robots on {report['servers']} servers sharing one Redis, a server stopped and "
          f"restarted every {report['chaos_every_s']:g} s ({report['kills']} SIGKILL, {report['clean_stops']} "
          f"SIGTERM) over {report['seconds']} s:", file=out)
    print(f"  dialogues finished {report['dialogues_finished']}/{report['robots']} ({report['identified']} "
          f"identified), {report['answers']} answers; acknowledged answers lost {report['acknowledged_lost']}, "
          f"applied twice {report['applied_twice']}", file=out)
    print(f"  answers resent after a server died and found applied already: {report['resent_and_found_applied']}; "
          f"reconnects {report['reconnects']}; turn latency p50 {lat.get('p50')} ms, p99 {lat.get('p99')} ms",
          file=out)
    return 0 if report["acknowledged_lost"] == 0 and report["applied_twice"] == 0 else 1


def _run_isolation(args: argparse.Namespace) -> dict[str, Any]:
    from ..bench.isolation import bench_isolation

    return bench_isolation(seconds=args.seconds, stuck=args.stuck)


def _show_isolation(report: dict[str, Any], args: argparse.Namespace, out: TextIO) -> int:
    print(f"one client's pings and answers while {report['stuck_clients']} other clients are stuck "
          f"({report['seconds_each']:g} s each case):", file=out)
    names = {"idle": "idle server (baseline)", "slow_images": "slow images being read",
             "locked_store_pings": "store file locked (pings)"}
    for key, name in names.items():
        row = report[key]
        print(f"  {name:<28} p50 {row['p50_ms']:7.2f} ms  p99 {row['p99_ms']:7.2f} ms  max {row['max_ms']:7.2f} ms"
              f"  ({row['requests']} requests)", file=out)
    return 0


def _run_memory(args: argparse.Namespace) -> dict[str, Any]:
    from ..bench.memory import bench_memory

    return bench_memory(sessions=args.sessions)


def _show_memory(report: dict[str, Any], args: argparse.Namespace, out: TextIO) -> int:
    print(f"resident memory of itr serve (SQLite store) as {report['sessions']} sessions are started and "
          "abandoned:", file=out)
    for n, mib in report["rss_mib"].items():
        print(f"  {n:>7} sessions  {mib:7.1f} MiB", file=out)
    print(f"  {report['ratio_to_1000']}x its memory after 1000; {report['cached_live_at_end']} kept in memory "
          "(the rest are in the store)", file=out)
    return 0


def _run_ros(args: argparse.Namespace) -> dict[str, Any]:
    from ..bench.ros import bench_ros
    return bench_ros(args.dialogues)


def _show_ros(report: dict[str, Any], args: argparse.Namespace, out: TextIO) -> int:
    from ..bench.ros import show_ros
    return show_ros(report, out)


def _run_serve(args: argparse.Namespace) -> dict[str, Any]:
    from ..bench.serve import bench_serve, bench_serve_objects

    if args.objects is not None:
        return bench_serve_objects(args.objects, flow=args.dialog)
    return bench_serve(args.sessions, flow=args.dialog, store=args.store)


def _show_serve(report: dict[str, Any], args: argparse.Namespace, out: TextIO) -> int:
    if "objects" in report:
        print(f"answers on a {report['objects']}-object scene ({report['flow']}, SQLite store, "
              f"{report['dialogues']} dialogues), and on a {report['baseline_objects']}-object scene in the same run "
              "(baseline):", file=out)
        for key, name in (("cached_ms", "cached (session in memory)"), ("uncached_ms", "uncached (revived)"),
                          ("cached_still_ms", "cached, narrowing nothing"),
                          ("uncached_still_ms", "uncached, narrowing nothing")):
            for prefix, size in (("", report["objects"]), ("baseline_", report["baseline_objects"])):
                row = report[prefix + key]
                cpu = (f"; server CPU {row['server_cpu_per_answer']:.1f} ms an answer, with the start"
                       if "server_cpu_per_answer" in row else "")
                print(f"  {name:<28} {size:>6} objects  p50 {row['p50']:8.1f} ms  max {row['max']:8.1f} ms  "
                      f"({row['answers']} answers{cpu})", file=out)
        for prefix, size in (("", report["objects"]), ("baseline_", report["baseline_objects"])):
            row = report[prefix + "start_ms"]
            print(f"  {'start':<28} {size:>6} objects  p50 {row['p50']:8.1f} ms  max {row['max']:8.1f} ms  "
                  f"({row['answers']} starts)", file=out)
        return 0
    lat = report["latency_ms"]
    print(f"{report['sessions']} concurrent sessions over TCP ({report['flow']}, {report['store']} store): "
          f"{report['requests']} requests ({report['turns']} answers) in {report['seconds']} s = "
          f"{report['requests_per_second']} requests/s; latency p50 {lat['p50']} ms, p99 {lat['p99']} ms, "
          f"max {lat['max']} ms; outcomes {report['outcomes']}", file=out)
    return 0
