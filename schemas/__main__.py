"""``python -m schemas export DIR``: write the JSON Schema of every message model."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from schemas import ALL_MODELS


def export(directory: Path) -> list[Path]:
    directory.mkdir(parents=True, exist_ok=True)
    written = []
    for model in ALL_MODELS:
        path = directory / f"{model.schema_name}.v{model.schema_version}.json"
        path.write_text(json.dumps(model.json_schema(), indent=2, sort_keys=True) + "\n")
        written.append(path)
    return written


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m schemas", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    exp = sub.add_parser("export", help="write every model's JSON Schema into DIR")
    exp.add_argument("directory", type=Path)
    sub.add_parser("list", help="print every schema id")
    args = parser.parse_args(argv)
    if args.command == "export":
        for path in export(args.directory):
            print(path)
    else:
        for model in ALL_MODELS:
            print(model.schema_id())
    return 0


if __name__ == "__main__":
    sys.exit(main())
