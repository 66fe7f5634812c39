# Compares the poses `hskel pose-gltf --at-keys` wrote from a GLB (POSED_DIR/pose_KK.obj) with the rig's own LBS of
# every pose (RIG_DIR/reconstructed_KK.obj): the same count, and every vertex within 1e-5 of the reference's
# diagonal. Usage: python3 compare_poses.py RIG_DIR POSED_DIR. Prints one line per pose; exits 1 on a mismatch.
import json
import math
import os
import sys


def vertices(path):
    with open(path) as f:
        return [tuple(float(x) for x in line.split()[1:4]) for line in f if line.startswith("v ")]


rig_dir, posed = sys.argv[1], sys.argv[2]
rig = json.load(open(os.path.join(rig_dir, "rig.json")))
ref = vertices(os.path.join(rig_dir, rig["reference_mesh"]))
diag = math.dist([min(v[c] for v in ref) for c in range(3)], [max(v[c] for v in ref) for c in range(3)])
n = len(rig["poses"])
got = sorted(f for f in os.listdir(posed) if f.startswith("pose_") and f.endswith(".obj"))
ok = len(got) == n
print("%s: %d poses from the GLB for %d in the rig" % (posed, len(got), n))
for k in range(min(n, len(got))):
    a = vertices(os.path.join(posed, "pose_%02d.obj" % k))
    b = vertices(os.path.join(rig_dir, "reconstructed_%02d.obj" % k))
    if len(a) != len(b):
        print("  pose %d: %d vertices, the rig's %d" % (k, len(a), len(b)))
        ok = False
        continue
    worst = max(math.dist(p, q) for p, q in zip(a, b)) / diag
    print("  pose %d: largest vertex distance %.2e of the diagonal" % (k, worst))
    ok = ok and worst <= 1e-5
sys.exit(0 if ok else 1)
