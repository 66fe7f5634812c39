# Blender's glTF and BVH importers on hskel's exports of one rig, run headless:
#   blender -b --factory-startup --python check_blender.py -- RIG_DIR GLB BVH
# RIG_DIR is the directory `hskel rig` wrote (rig.json: joints per pose; reconstructed_KK.obj: the reference skinned
# into pose K by our own LBS with the fitted weights; reference.obj). Checks, printing the numbers:
#   GLB: one armature whose bones are the rig's joints by name; a vertex group on the mesh for every bone; as many
#        keyframes as poses; at keyframe k the evaluated (skinned) mesh equals reconstructed_k within TOLERANCE of
#        the reference's diagonal.
#   BVH: one armature whose bones are the joints by (token) name; a frame per pose; at frame k every bone's head is
#        where the BVH file's own numbers put that joint (parsed here) within TOLERANCE of the diagonal; and it
#        reports how far those heads are from the rig's joints (what BVH's fixed offsets lose at junctions).
# Exits 1 on a failed check (after printing every check), 0 otherwise.
import json
import math
import os
import re
import sys

import numpy

# Debian's Blender 3.4 glTF importer uses numpy.bool, which numpy 1.24 removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

# Its BVH importer opens the file with mode 'rU', which Python 3.11 (Debian's, under Blender 3.4) removed.
import builtins  # noqa: E402

_open = builtins.open


def _open_without_u(file, mode="r", *args, **kwargs):
    return _open(file, mode.replace("U", "") if isinstance(mode, str) else mode, *args, **kwargs)


builtins.open = _open_without_u

import bpy  # noqa: E402
from mathutils import Matrix, Vector  # noqa: E402

TOLERANCE = 1e-4
failures = []


def check(ok, message):
    print(("ok    " if ok else "FAIL  ") + message)
    if not ok:
        failures.append(message)


def read_obj_vertices(path):
    out = []
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                out.append([float(x) for x in line.split()[1:4]])
    return numpy.array(out)


def token(name):
    # token_names in include/hskel/io/rig_export.h, for names that are unique after the change
    t = re.sub(r"[^A-Za-z0-9_.\-]+", "_", name)
    return t if t else "joint"


# Blender is Z up; both importers turn +Y up (glTF's, and the BVH importer with axis_up='Y') into +Z:
# (x, y, z) -> (x, -z, y). Back into the files' axes:
def to_source(v):
    return numpy.array([v[0], v[2], -v[1]])


def keyframes(action):
    frames = set()
    for fc in action.fcurves:
        for kp in fc.keyframe_points:
            frames.add(round(kp.co[0], 4))
    return sorted(frames)


def empty_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)


def check_glb(glb, rig, rig_dir, diagonal):
    empty_scene()
    bpy.ops.import_scene.gltf(filepath=glb)
    arms = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
    meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    check(len(arms) == 1 and len(meshes) == 1, "GLB: one armature and one mesh (%d, %d)" % (len(arms), len(meshes)))
    arm, mesh = arms[0], meshes[0]
    names = [j["name"] for j in rig["joints"]]
    bones = [b.name for b in arm.data.bones]
    check(sorted(bones) == sorted(names), "GLB: %d bones named as the rig's %d joints" % (len(bones), len(names)))
    groups = [g.name for g in mesh.vertex_groups]
    check(all(b in groups for b in bones), "GLB: a vertex group for every bone (%d groups, %d bones)" % (len(groups), len(bones)))
    N = len(rig["poses"])
    frames = keyframes(arm.animation_data.action) if arm.animation_data and arm.animation_data.action else []
    check(len(frames) == N, "GLB: %d keyframes for %d poses (frames %s)" % (len(frames), N, frames[:8]))
    scene = bpy.context.scene
    worst = 0.0
    for k, frame in enumerate(frames[:N]):
        scene.frame_set(int(round(frame)))
        depsgraph = bpy.context.evaluated_depsgraph_get()
        ev = mesh.evaluated_get(depsgraph)
        me = ev.to_mesh()
        M = ev.matrix_world
        got = numpy.array([to_source(M @ v.co) for v in me.vertices])
        ev.to_mesh_clear()
        want = read_obj_vertices(os.path.join(rig_dir, "reconstructed_%02d.obj" % k))
        if got.shape != want.shape:
            check(False, "GLB: pose %d: %d vertices in Blender, %d in the rig" % (k, len(got), len(want)))
            continue
        dev = float(numpy.max(numpy.linalg.norm(got - want, axis=1))) / diagonal
        worst = max(worst, dev)
        check(dev <= TOLERANCE, "GLB: pose %d at frame %g: skinned mesh off our LBS by %.2e of the diagonal" % (k, frame, dev))
    print("GLB: largest deviation over the poses %.2e of the diagonal" % worst)


def parse_bvh(path):
    """Joints (name, parent, offset, channel count) and frames of a BVH, and every joint's position per frame
    composed as BVH defines it (R = the channels' rotations in their order, world = parent x [R | offset])."""
    words = open(path).read().split()
    i, stack, joints = 0, [], []
    assert words[i] == "HIERARCHY"
    i += 1
    while words[i] != "MOTION":
        w = words[i]
        if w in ("ROOT", "JOINT"):
            joints.append({"name": words[i + 1], "parent": stack[-1] if stack else -1})
            stack.append(len(joints) - 1)
            i += 3  # name {
        elif w == "OFFSET":
            joints[stack[-1]]["offset"] = numpy.array([float(x) for x in words[i + 1:i + 4]])
            i += 4
        elif w == "CHANNELS":
            n = int(words[i + 1])
            joints[stack[-1]]["channels"] = words[i + 2:i + 2 + n]
            i += 2 + n
        elif w == "End":
            i += 8  # End Site { OFFSET x y z }
        elif w == "}":
            stack.pop()
            i += 1
        else:
            raise ValueError("unexpected word %r in %s" % (w, path))
    frames = int(words[i + 2])
    i += 6  # MOTION Frames: n Frame Time: dt
    per = sum(len(j["channels"]) for j in joints)
    values = [float(x) for x in words[i:i + frames * per]]
    positions = []
    for k in range(frames):
        f = values[k * per:(k + 1) * per]
        c = 0
        world = []
        P = []
        for j in joints:
            pos = numpy.zeros(3)
            R = numpy.eye(3)
            for ch in j["channels"]:
                x = f[c]
                c += 1
                if ch.endswith("position"):
                    pos["XYZ".index(ch[0])] = x
                else:
                    a = math.radians(x)
                    ax = "XYZ".index(ch[0])
                    r = numpy.eye(3)
                    i1, i2 = [(1, 2), (2, 0), (0, 1)][ax]
                    r[i1, i1] = r[i2, i2] = math.cos(a)
                    r[i1, i2], r[i2, i1] = -math.sin(a), math.sin(a)
                    R = R @ r
            p = j["parent"]
            if p < 0:
                world.append(R)
                P.append(pos)
            else:
                world.append(world[p] @ R)
                P.append(P[p] + world[p] @ j["offset"])
        positions.append(numpy.array(P))
    return joints, positions


def check_bvh(bvh, rig, diagonal):
    empty_scene()
    bpy.ops.import_anim.bvh(filepath=bvh, axis_forward="-Z", axis_up="Y", rotate_mode="NATIVE")
    arms = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
    check(len(arms) == 1, "BVH: one armature (%d)" % len(arms))
    arm = arms[0]
    names = [token(j["name"]) for j in rig["joints"]]
    bones = [b.name for b in arm.data.bones]
    check(sorted(bones) == sorted(names), "BVH: %d bones named as the rig's %d joints" % (len(bones), len(names)))
    N = len(rig["poses"])
    frames = keyframes(arm.animation_data.action)
    check(len(frames) == N, "BVH: %d frames for %d poses" % (len(frames), N))
    joints, positions = parse_bvh(bvh)
    index = {token(j["name"]): i for i, j in enumerate(rig["joints"])}
    scene = bpy.context.scene
    worst_file, worst_rig = 0.0, 0.0
    for k, frame in enumerate(frames[:N]):
        scene.frame_set(int(round(frame)))
        bpy.context.view_layer.update()
        file_dev = rig_dev = 0.0
        for jn, j in enumerate(joints):
            pb = arm.pose.bones[j["name"]]
            head = to_source(arm.matrix_world @ pb.head)
            file_dev = max(file_dev, float(numpy.linalg.norm(head - positions[k][jn])) / diagonal)
            truth = numpy.array(rig["joints"][index[j["name"]]]["positions"][k])
            rig_dev = max(rig_dev, float(numpy.linalg.norm(head - truth)) / diagonal)
        worst_file, worst_rig = max(worst_file, file_dev), max(worst_rig, rig_dev)
        check(file_dev <= TOLERANCE, "BVH: pose %d at frame %g: joints off the file's by %.2e, off the rig's by %.2e of the diagonal"
              % (k, frame, file_dev, rig_dev))
    print("BVH: largest deviation over the poses: from the file's joints %.2e, from the rig's %.2e of the diagonal"
          % (worst_file, worst_rig))


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    rig_dir, glb, bvh = args[0], args[1], args[2]
    rig = json.load(open(os.path.join(rig_dir, "rig.json")))
    ref = read_obj_vertices(os.path.join(rig_dir, rig["reference_mesh"]))
    diagonal = float(numpy.linalg.norm(ref.max(axis=0) - ref.min(axis=0)))
    print("rig %s: %d joints, %d poses, %d reference vertices" % (rig_dir, len(rig["joints"]), len(rig["poses"]), len(ref)))
    check_glb(glb, rig, rig_dir, diagonal)
    check_bvh(bvh, rig, diagonal)
    print("%d checks failed" % len(failures))
    sys.stdout.flush()
    os._exit(1 if failures else 0)


try:
    main()
except Exception as e:  # a failure inside Blender must not leave it running or exit 0
    import traceback
    traceback.print_exc()
    sys.stdout.flush()
    os._exit(1)
