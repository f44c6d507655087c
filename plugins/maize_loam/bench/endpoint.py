"""One Table 4 row: the end point's distance from the goal over the path (both paths from their
start, translation only), the APE (agrimap-cli eval traj, origin alignment), frames/s from the
run's report and the Table 5 figures from its metrics."""
import json
import math
import sys


def load(path):
    poses = {}
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        v = [float(x) for x in line.split()]
        poses[round(v[0], 2)] = v[1:4]
    return poses


ref, est = load(sys.argv[1]), load(sys.argv[2])
report, ape = json.load(open(sys.argv[3])), json.load(open(sys.argv[4]))
days, pipeline = sys.argv[5], sys.argv[6]
keys = sorted(k for k in est if k in ref)
length = sum(math.dist(ref[a], ref[b]) for a, b in zip(keys, keys[1:]))
travel = lambda p: [p[keys[-1]][i] - p[keys[0]][i] for i in range(3)]
end = math.dist(travel(ref), travel(est))
m = report.get("metrics", {})
fps = report["frames"] / report["wall_time_s"]
apet = ape.get("ape", {}).get("translation_m", {}).get("mean", float("nan"))
aper = ape.get("ape", {}).get("rotation_deg", {}).get("mean", float("nan"))
matched = m.get("map.stalks_matched_per_sweep")
success = m.get("map.association_success")
fmt = lambda v, f: "-" if v is None else f.format(v)
print(f"| {days} | {pipeline} | {length:.2f} | {end:.3f} | {100 * end / length:.2f} | "
      f"{apet:.3f} | {aper:.2f} | {fps:.1f} | {fmt(matched, '{:.1f}')} | "
      f"{fmt(None if success is None else 100 * success, '{:.1f}')} |")
