"""Render the Blender/Cycles ground-truth fixtures for ssao.

Run (Blender 3.4, headless):

    nice blender -b --factory-startup -P make_fixtures.py -- OUTDIR [SCENE ...]
            [--samples N] [--threads N] [--percent P]
    nice blender -b --factory-startup -P make_fixtures.py -- --depth-only OUT.exr

With no SCENE names every scene in SCENES is rendered.  For each scene NAME it
writes OUTDIR/NAME.exr (multilayer OpenEXR, FLOAT 32-bit, ZIP) with the passes

    ViewLayer.Depth.Z               planar camera depth, sky = 1e10
    ViewLayer.Normal.X/Y/Z          world-space shading normal, sky = 0
    ViewLayer.AO.R/G/B              Cycles AO pass, world AO distance = R

and OUTDIR/NAME.json, the camera JSON that is also stored, on one line, in the
EXR's "Note" header attribute.

--depth-only OUT.exr renders the sphere_on_floor geometry at 320x180, 16 spp,
and writes a single-layer EXR whose only channel is the FLOAT channel "Z"
(Blender 3.4 cannot write a Z-only single-layer EXR itself: it renders a
temporary uncompressed multilayer EXR, and this script re-writes its depth
channel as "Z" with a small OpenEXR writer below).

Every scene is built here from Blender primitives; nothing is loaded.
"""

import json
import math
import os
import struct
import sys
import tempfile
import time

import bpy
from mathutils import Vector

AO_DISTANCE = 1.0        # R: world light_settings.distance, "ao_distance" in the JSON
RES_X, RES_Y = 640, 360
SAMPLES = 512
FOV_X_DEG = 60.0
CLIP_START, CLIP_END = 0.05, 200.0
NOTE_MAX = 511           # Blender's stamp note buffer is char[512]


# --------------------------------------------------------------------------
# scene building
# --------------------------------------------------------------------------

def clear_scene():
    """Delete the factory cube, light and camera (and anything else)."""
    for ob in list(bpy.data.objects):
        bpy.data.objects.remove(ob, do_unlink=True)
    for coll in (bpy.data.meshes, bpy.data.lights, bpy.data.cameras, bpy.data.materials):
        for block in list(coll):
            coll.remove(block)


def _finish(ob, name, smooth):
    ob.name = name
    if smooth:
        bpy.ops.object.shade_smooth()
        # Auto smooth keeps hard edges (cylinder caps) hard.
        ob.data.use_auto_smooth = True
        ob.data.auto_smooth_angle = math.radians(40.0)
    else:
        bpy.ops.object.shade_flat()
    return ob


def add_floor(size=40.0):
    """Horizontal plane z = 0, normal +Z, size x size centred on the origin."""
    bpy.ops.mesh.primitive_plane_add(size=1.0, location=(0.0, 0.0, 0.0))
    ob = bpy.context.active_object
    ob.scale = (size, size, 1.0)
    return _finish(ob, "Floor", smooth=False)


def add_wall(y, width=40.0, height=20.0):
    """Vertical plane y = const, z in [0, height], normal -Y (towards the camera)."""
    bpy.ops.mesh.primitive_plane_add(size=1.0, location=(0.0, y, height / 2.0),
                                     rotation=(math.radians(90.0), 0.0, 0.0))
    ob = bpy.context.active_object
    ob.scale = (width, height, 1.0)
    return _finish(ob, "Wall", smooth=False)


def add_box(name, center, size):
    bpy.ops.mesh.primitive_cube_add(size=1.0, location=center)
    ob = bpy.context.active_object
    ob.scale = size
    return _finish(ob, name, smooth=False)


def add_sphere(name, center, radius):
    bpy.ops.mesh.primitive_uv_sphere_add(segments=64, ring_count=32, radius=radius,
                                         location=center)
    return _finish(bpy.context.active_object, name, smooth=True)


def add_cylinder(name, center, radius, depth):
    bpy.ops.mesh.primitive_cylinder_add(vertices=48, radius=radius, depth=depth,
                                        location=center)
    return _finish(bpy.context.active_object, name, smooth=True)


def add_camera(location, target):
    cam_data = bpy.data.cameras.new("Camera")
    cam_data.type = 'PERSP'
    cam_data.sensor_fit = 'HORIZONTAL'
    cam_data.lens_unit = 'FOV'
    cam_data.angle = math.radians(FOV_X_DEG)   # with HORIZONTAL fit: angle == angle_x
    cam_data.shift_x = cam_data.shift_y = 0.0
    cam_data.clip_start = CLIP_START
    cam_data.clip_end = CLIP_END
    cam = bpy.data.objects.new("Camera", cam_data)
    bpy.context.scene.collection.objects.link(cam)
    cam.location = location
    direction = Vector(target) - Vector(location)
    cam.rotation_mode = 'XYZ'
    cam.rotation_euler = direction.to_track_quat('-Z', 'Y').to_euler()
    bpy.context.scene.camera = cam
    return cam


def scene_sphere_on_floor():
    """Contact darkening: unit sphere resting on a large floor."""
    add_floor()
    add_sphere("Sphere", (0.0, 0.0, 1.0), 1.0)
    add_camera(location=(0.0, -6.0, 2.2), target=(0.0, 0.0, 0.7))


def scene_crease_box():
    """Crease and corner darkening: floor meets a wall at 90 degrees, a box in the corner."""
    add_floor()
    add_wall(y=3.0)
    # 1.2 x 1.0 x 0.8 box touching both the wall (y = 3) and the floor (z = 0).
    add_box("Box", center=(0.6, 3.0 - 0.5, 0.4), size=(1.2, 1.0, 0.8))
    add_camera(location=(-3.2, -3.0, 2.6), target=(0.2, 2.6, 0.4))


def scene_pillars_wall():
    """Halo / thickness case: thin pillars 0.5 units before a wall."""
    add_floor()
    add_wall(y=2.0)
    for i, x in enumerate((-1.8, -0.6, 0.6, 1.8)):
        # radius 0.1, height 3, axis 0.5 before the wall (gap 0.4 to its surface)
        add_cylinder("Pillar%d" % i, center=(x, 1.5, 1.5), radius=0.1, depth=3.0)
    add_camera(location=(0.4, -4.5, 1.6), target=(0.0, 2.0, 1.1))


SCENES = {
    "sphere_on_floor": scene_sphere_on_floor,
    "crease_box": scene_crease_box,
    "pillars_wall": scene_pillars_wall,
}


# --------------------------------------------------------------------------
# render settings
# --------------------------------------------------------------------------

def setup_world(scene):
    world = scene.world or bpy.data.worlds.new("World")
    scene.world = world
    world.use_nodes = False          # plain black background
    world.color = (0.0, 0.0, 0.0)
    world.light_settings.distance = AO_DISTANCE
    world.light_settings.use_ambient_occlusion = False   # no AO added to Combined


def setup_render(scene, res, samples, threads, multilayer_codec='ZIP'):
    r = scene.render
    r.engine = 'CYCLES'
    c = scene.cycles
    c.device = 'CPU'
    c.samples = samples
    c.use_adaptive_sampling = False     # every pixel gets exactly `samples` samples
    c.use_denoising = False
    c.pixel_filter_type = 'BOX'
    c.filter_width = 0.01
    c.seed = 0
    c.use_animated_seed = False
    # The AO pass is computed at the camera-ray hit; bounces only cost time.
    c.max_bounces = 0
    c.diffuse_bounces = c.glossy_bounces = c.transmission_bounces = 0
    c.volume_bounces = c.transparent_max_bounces = 0
    c.caustics_reflective = c.caustics_refractive = False

    r.resolution_x, r.resolution_y = res
    r.resolution_percentage = 100
    r.pixel_aspect_x = r.pixel_aspect_y = 1.0
    r.use_border = False
    r.film_transparent = False
    r.threads_mode = 'FIXED'
    r.threads = threads
    r.use_persistent_data = False
    r.use_compositing = False
    r.use_sequencer = False

    vl = scene.view_layers[0]
    vl.name = "ViewLayer"
    vl.use_pass_combined = False
    vl.use_pass_z = True
    vl.use_pass_normal = True
    vl.use_pass_ambient_occlusion = True
    vl.use_pass_mist = vl.use_pass_vector = vl.use_pass_uv = False
    vl.use_pass_object_index = vl.use_pass_material_index = False
    if hasattr(vl, "cycles"):
        vl.cycles.denoising_store_passes = False

    im = r.image_settings
    im.file_format = 'OPEN_EXR_MULTILAYER'
    im.color_depth = '32'
    im.exr_codec = multilayer_codec
    im.use_preview = False

    # Metadata: only the Note, nothing burnt into the image.
    r.use_stamp = False
    for flag in ("date", "time", "render_time", "frame", "frame_range", "memory",
                 "hostname", "camera", "lens", "scene", "marker", "filename",
                 "sequencer_strip", "labels"):
        setattr(r, "use_stamp_" + flag, False)
    r.use_stamp_note = True


def camera_json(scene, name):
    bpy.context.view_layer.update()
    cam = scene.camera
    m = cam.matrix_world

    def num(v):
        # 7 significant digits (float32 precision), so 2.6 reads 2.6, not 2.5999999;
        # float32 round-off near zero (|v| < 1e-6) and "-0.0" become 0.0.
        v = float("%.7g" % float(v))
        return 0.0 if abs(v) < 1e-6 else v

    data = {
        "fov_x_deg": num(math.degrees(cam.data.angle_x)),
        "cam_to_world": [[num(m[i][j]) for j in range(4)] for i in range(4)],
        "near": num(cam.data.clip_start),
        "far": num(cam.data.clip_end),
        "ao_distance": num(scene.world.light_settings.distance),
        "scene": name,
    }
    text = json.dumps(data)
    if len(text) > NOTE_MAX:
        raise RuntimeError("camera JSON too long for the EXR Note (%d)" % len(text))
    return text


def render_to(scene, path):
    scene.render.filepath = path
    t0 = time.time()
    bpy.ops.render.render(write_still=True)
    return time.time() - t0


def render_scene(name, outdir, samples, threads, percent):
    clear_scene()
    scene = bpy.context.scene
    SCENES[name]()
    setup_world(scene)
    res = (RES_X * percent // 100, RES_Y * percent // 100)
    setup_render(scene, res, samples, threads)
    note = camera_json(scene, name)
    scene.render.stamp_note_text = note
    with open(os.path.join(outdir, name + ".json"), "w") as f:
        f.write(note + "\n")
    exr = os.path.join(outdir, name + ".exr")
    dt = render_to(scene, exr)
    print("FIXTURE %s %dx%d %d spp %d thread(s): %.1f s -> %s (%d bytes)"
          % (name, res[0], res[1], samples, threads, dt, exr, os.path.getsize(exr)),
          flush=True)


# --------------------------------------------------------------------------
# depth-only fixture: a minimal OpenEXR reader (uncompressed scanline) and
# writer (single FLOAT channel), enough for the file Blender wrote above.
# --------------------------------------------------------------------------

def _read_attrs(f):
    attrs = {}
    while True:
        name = b""
        while True:
            ch = f.read(1)
            if ch == b"\0":
                break
            name += ch
        if not name:
            return attrs
        typ = b""
        while True:
            ch = f.read(1)
            if ch == b"\0":
                break
            typ += ch
        size = struct.unpack("<i", f.read(4))[0]
        attrs[name.decode()] = (typ.decode(), f.read(size))


def read_uncompressed_exr_channel(path, wanted):
    """Return (width, height, list of floats in file order, top row first)."""
    with open(path, "rb") as f:
        magic, version = struct.unpack("<ii", f.read(8))
        if magic != 20000630 or (version & 0x1A00):   # tiled, deep or multipart
            raise RuntimeError("%s: not a plain single-part scanline EXR" % path)
        attrs = _read_attrs(f)
        if attrs["compression"][1][0] != 0:
            raise RuntimeError("%s: expected NO_COMPRESSION" % path)
        xmin, ymin, xmax, ymax = struct.unpack("<iiii", attrs["dataWindow"][1])
        w, h = xmax - xmin + 1, ymax - ymin + 1
        chans, raw = [], attrs["channels"][1]
        pos = 0
        while raw[pos] != 0:
            end = raw.index(b"\0", pos)
            cname = raw[pos:end].decode()
            ptype = struct.unpack("<i", raw[end + 1:end + 5])[0]
            chans.append((cname, 4 if ptype in (1, 2) else 2, ptype))
            pos = end + 1 + 16
        if wanted not in [c[0] for c in chans]:
            raise RuntimeError("%s: no channel %s in %s" % (path, wanted, chans))
        offsets = struct.unpack("<%dq" % h, f.read(8 * h))
        out = [0.0] * (w * h)
        for off in offsets:
            f.seek(off)
            y, size = struct.unpack("<ii", f.read(8))
            line = f.read(size)
            p = 0
            for cname, nbytes, ptype in chans:
                if cname == wanted:
                    if ptype != 2:
                        raise RuntimeError("channel %s is not FLOAT" % wanted)
                    vals = struct.unpack("<%df" % w, line[p:p + 4 * w])
                    out[(y - ymin) * w:(y - ymin + 1) * w] = vals
                p += nbytes * w
        return w, h, out


def write_z_only_exr(path, w, h, values):
    def attr(name, typ, payload):
        return name.encode() + b"\0" + typ.encode() + b"\0" + struct.pack("<i", len(payload)) + payload

    channels = b"Z\0" + struct.pack("<iB3xii", 2, 0, 1, 1) + b"\0"   # FLOAT, linear=0, 1x1
    box = struct.pack("<iiii", 0, 0, w - 1, h - 1)
    header = (attr("channels", "chlist", channels)
              + attr("compression", "compression", b"\0")                # NO_COMPRESSION
              + attr("dataWindow", "box2i", box)
              + attr("displayWindow", "box2i", box)
              + attr("lineOrder", "lineOrder", b"\0")                    # INCREASING_Y
              + attr("pixelAspectRatio", "float", struct.pack("<f", 1.0))
              + attr("screenWindowCenter", "v2f", struct.pack("<ff", 0.0, 0.0))
              + attr("screenWindowWidth", "float", struct.pack("<f", 1.0))
              + b"\0")
    start = 8 + len(header) + 8 * h
    line_size = 8 + 4 * w
    with open(path, "wb") as f:
        f.write(struct.pack("<ii", 20000630, 2))
        f.write(header)
        f.write(struct.pack("<%dq" % h, *[start + y * line_size for y in range(h)]))
        for y in range(h):
            f.write(struct.pack("<ii", y, 4 * w))
            f.write(struct.pack("<%df" % w, *values[y * w:(y + 1) * w]))


def render_depth_only(out_path, threads):
    clear_scene()
    scene = bpy.context.scene
    SCENES["sphere_on_floor"]()
    setup_world(scene)
    setup_render(scene, (320, 180), 16, threads, multilayer_codec='NONE')
    vl = scene.view_layers[0]
    vl.use_pass_normal = False
    vl.use_pass_ambient_occlusion = False
    note = camera_json(scene, "sphere_on_floor")
    scene.render.use_stamp_note = False
    with tempfile.TemporaryDirectory() as tmp:
        tmp_exr = os.path.join(tmp, "depth_ml.exr")
        dt = render_to(scene, tmp_exr)
        w, h, z = read_uncompressed_exr_channel(tmp_exr, "ViewLayer.Depth.Z")
    write_z_only_exr(out_path, w, h, z)
    print("FIXTURE depth-only %dx%d 16 spp: %.1f s -> %s (%d bytes), depth %.4g..%.4g"
          % (w, h, dt, out_path, os.path.getsize(out_path), min(z), max(z)), flush=True)
    print("FIXTURE depth-only camera: " + note, flush=True)


# --------------------------------------------------------------------------

def main(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    samples, threads, percent, depth_only = SAMPLES, 1, 100, None
    rest = []
    i = 0
    while i < len(args):
        a = args[i]
        if a in ("--samples", "--threads", "--percent", "--depth-only"):
            if i + 1 >= len(args):
                raise SystemExit("missing value after " + a)
            v = args[i + 1]
            if a == "--depth-only":
                depth_only = v
            elif a == "--samples":
                samples = int(v)
            elif a == "--threads":
                threads = int(v)
            else:
                percent = int(v)
            i += 2
        else:
            rest.append(a)
            i += 1
    if depth_only:
        os.makedirs(os.path.dirname(os.path.abspath(depth_only)), exist_ok=True)
        render_depth_only(depth_only, threads)
        return
    if not rest:
        raise SystemExit("usage: blender -b --factory-startup -P make_fixtures.py -- "
                         "OUTDIR [SCENE ...] | --depth-only OUT.exr")
    outdir, names = rest[0], rest[1:] or list(SCENES)
    for n in names:
        if n not in SCENES:
            raise SystemExit("unknown scene %r (have: %s)" % (n, ", ".join(SCENES)))
    os.makedirs(outdir, exist_ok=True)
    for n in names:
        render_scene(n, outdir, samples, threads, percent)


if __name__ == "__main__":
    try:
        main(sys.argv)
    except SystemExit as e:
        print(e, file=sys.stderr)
        sys.exit(1 if e.code not in (0, None) else 0)
