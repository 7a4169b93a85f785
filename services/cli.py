"""``smmp``: the command line of the system.

smmp up [--scene S] [--clock C]        start everything on this machine
smmp goal FACT...                      submit a goal, print its id, follow it
smmp intervene move tea_can X Y Z      move an object (also: joint, add-ped, remove-ped)
smmp watch                             live events with a progress display
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

import httpx

URL = os.environ.get("SMMP_GATEWAY_URL", "http://127.0.0.1:8080")


def _client(args) -> httpx.Client:
    token = os.environ.get("SMMP_GATEWAY_TOKEN")
    headers = {"Authorization": f"Bearer {token}"} if token else {}
    return httpx.Client(base_url=args.url, timeout=30.0, headers=headers)


def _goal(args) -> int:
    with _client(args) as c:
        resp = c.post("/v1/goals", json={"facts": args.facts})
        if resp.status_code != 202:
            print(f"refused ({resp.status_code}): {resp.json().get('detail')}", file=sys.stderr)
            return 1
        goal_id = resp.json()["id"]
        print(goal_id, flush=True)
        if args.no_follow:
            return 0
        seen = 0
        while True:
            goal = c.get(f"/v1/goals/{goal_id}").json()
            for plan in goal["plans"][seen:]:
                print(f"plan v{plan['version']} ({plan['reason']}): {', '.join(plan['actions'])}")
            seen = len(goal["plans"])
            bar = "#" * int(goal["progress"] * 30)
            print(
                f"\r[{bar:<30}] {goal['status']:<9} {goal.get('current_action') or ''}   ",
                end="",
                flush=True,
            )
            if goal["status"] in ("succeeded", "failed"):
                print(f"\n{goal['status']}" + (f": {goal['reason']}" if goal["reason"] else ""))
                return 0 if goal["status"] == "succeeded" else 1
            time.sleep(0.5)


def _intervene(args) -> int:
    body: dict
    if args.what == "move":
        body = {
            "kind": "move_object",
            "object": args.object,
            "position": [float(v) for v in args.values[:3]],
        }
    elif args.what == "joint":
        body = {"kind": "set_joint", "object": args.object, "value": float(args.values[0])}
    elif args.what == "add-ped":
        x, y, vx, vy = (float(v) for v in ([*args.values, "0", "0"])[:4])
        body = {
            "kind": "add_pedestrian",
            "id": args.object,
            "position": [x, y],
            "velocity": [vx, vy],
        }
    else:
        body = {"kind": "remove_pedestrian", "id": args.object}
    with _client(args) as c:
        resp = c.post("/v1/interventions", json=body)
    print(json.dumps(resp.json()))
    return 0 if resp.status_code == 200 else 1


def _watch(args) -> int:
    with httpx.stream("GET", f"{args.url}/v1/events", timeout=None) as resp:
        for line in resp.iter_lines():
            if not line.startswith("data:"):
                continue
            e = json.loads(line[5:])
            if e.get("kind") == "goal_status":
                bar = "#" * int(e.get("progress", 0) * 30)
                print(
                    f"\r[{bar:<30}] {e['status']:<9} {e.get('current_action') or ''}   ",
                    end="",
                    flush=True,
                )
            else:
                print(
                    f"\n[t={e.get('stamp', 0):7.1f} s] {e['kind']:<12} {e['message']}", flush=True
                )
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="smmp", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--url", default=URL, help="the gateway (env SMMP_GATEWAY_URL)")
    sub = parser.add_subparsers(dest="command", required=True)
    up = sub.add_parser("up", help="start the router and every service")
    up.add_argument("--scene", default="household")
    up.add_argument("--clock", choices=["lockstep", "realtime"], default="realtime")
    goal = sub.add_parser("goal", help="submit a goal and follow it")
    goal.add_argument("facts", nargs="+", help='e.g. "(on tea_can tea_table)"')
    goal.add_argument("--no-follow", action="store_true")
    iv = sub.add_parser("intervene", help="change the world as a person would")
    iv.add_argument("what", choices=["move", "joint", "add-ped", "remove-ped"])
    iv.add_argument("object", help="object name, or pedestrian id")
    iv.add_argument("values", nargs="*", help="x y z | value | x y vx vy")
    sub.add_parser("watch", help="live events and progress")
    args = parser.parse_args(argv)
    if args.command == "up":
        from services.__main__ import main as services_main

        return services_main(["up", "--scene", args.scene, "--clock", args.clock])
    return {"goal": _goal, "intervene": _intervene, "watch": _watch}[args.command](args)


if __name__ == "__main__":
    sys.exit(main())
