"""`navplan demo`: translate the bundled example instructions on the bundled example map
(navplan/examples) and draw each plan; needs no dataset."""
from __future__ import annotations

from pathlib import Path

from .cmd_translate import format_result
from .common import add_bundled_model_arg, add_device_arg, threads_int, writable_dir
from ..draw.show import draw_attention, draw_map, path_edges, write_attention_data
from ..instructions import read_examples
from ...api import Navigator
from ...core.paths import EXAMPLE_FLOOR, EXAMPLE_GOLD
from ...experiments.floors import load_floors
from ...maps.mapfile import load_map


def register(sub) -> None:
    p = sub.add_parser("demo", help="translate the bundled examples and draw their plans",
                       description="Translate navplan/examples/instructions.txt on "
                                   "navplan/examples/floor.json and write pictures.")
    add_bundled_model_arg(p)
    p.add_argument("--out", default="demo-output", metavar="DIR")
    p.add_argument("--no-pictures", action="store_true", help="only print the plans")
    p.add_argument("--threads", type=threads_int, default=1)
    add_device_arg(p)
    p.set_defaults(func=run)


def run(args) -> int:
    if not args.no_pictures:
        writable_dir(args.out, "--out")
    m = load_map(EXAMPLE_FLOOR)
    examples = read_examples()
    nav = Navigator.load(args.model, threads=args.threads, device=args.device)
    results = nav.translate_many([(text, m, start) for _, start, text in examples])
    # the plans written by hand for the same instructions: the demo says which are right
    gold = {(it.start, it.instruction): it.behaviors
            for floor in load_floors(EXAMPLE_GOLD) for it in floor.items}
    out = Path(args.out)
    right = 0
    for k, ((_, start, text), r) in enumerate(zip(examples, results), 1):
        print(f"[{k}] from {start}: {text}\n{format_result(r)}")
        plan = gold.get((start, text))
        if plan is not None:
            right += r.behaviors == plan
            print("right:      " + ("yes" if r.behaviors == plan else
                                    "no; written by hand: " + " ".join(plan)))
        if not args.no_pictures:
            d = out / f"{k:02d}"
            d.mkdir(parents=True, exist_ok=True)
            draw_map(m, d / "map.png", start=start, predicted=r.behaviors,
                     title=f"{text!r} from {start}")
            att = nav.translate(text, m, start, attention=True).attention
            assert att is not None      # (asked for)
            draw_attention(att, d, path_edges(m, start, r.behaviors))
            write_attention_data(att, d / "attention.json")
            print(f"pictures: {d}/")
        print()
    print(f"exactly right: {right} of {len(examples)} (the plans written by hand: "
          f"navplan/examples/{EXAMPLE_GOLD.name})")
    return 0
