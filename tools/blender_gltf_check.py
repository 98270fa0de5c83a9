# Opens a glTF 2.0 file in Blender, headless, and prints what Blender made of it: objects, meshes, materials,
# images, triangles and the bounding box, so they can be compared with what the writer says it wrote
# (gvins_scene_gen's printout, the file's own accessors). A manual check that our worlds open in Blender
# (doc/world_generator.md, "Blender"); Blender is not a dependency of the project.
#
#   blender -b --factory-startup --python tools/blender_gltf_check.py -- FILE.gltf [RENDER.png]
#
# With RENDER.png it also renders one Workbench image from above the scene's bounding box.
import sys

import bpy
import numpy
from mathutils import Vector

# Debian 12's Blender 3.4.1 ships a glTF importer that still uses numpy's `np.bool`, which numpy 1.24 (Debian 12's)
# removed: every import of a mesh with normals then fails with "module 'numpy' has no attribute 'bool'"
# (KhronosGroup/glTF-Blender-IO issue 1844, fixed in Blender 3.5, not in 3.4). Restore the alias it meant; in the
# GUI, choose Shading "Flat" or "Smooth" in the import options instead of the default "Use Normal Data".
numpy.bool = bool


def main():
    args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if not args:
        print("usage: blender -b --factory-startup --python tools/blender_gltf_check.py -- FILE.gltf [RENDER.png]")
        sys.exit(2)
    # Start from an empty scene: the factory startup file holds a cube, a camera and a light.
    bpy.ops.wm.read_factory_settings(use_empty=True)
    result = bpy.ops.import_scene.gltf(filepath=args[0])
    print("import:", result)

    meshes = [o for o in bpy.data.objects if o.type == "MESH"]
    triangles = 0
    lo = Vector((float("inf"),) * 3)
    hi = Vector((float("-inf"),) * 3)
    for o in meshes:
        me = o.data
        me.calc_loop_triangles()
        triangles += len(me.loop_triangles)
        for v in me.vertices:
            w = o.matrix_world @ v.co
            lo = Vector(map(min, lo, w))
            hi = Vector(map(max, hi, w))
    print("objects:", len(bpy.data.objects), "mesh objects:", len(meshes), "meshes:", len(bpy.data.meshes))
    print("materials:", len(bpy.data.materials), sorted(m.name for m in bpy.data.materials))
    print("images:", len(bpy.data.images), "missing:",
          [i.name for i in bpy.data.images if i.size[0] == 0 or i.size[1] == 0])
    print("vertices:", sum(len(o.data.vertices) for o in meshes), "triangles:", triangles)
    # Blender is z-up: the importer turns glTF's y-up (x, y, z) into Blender's (x, -z, y).
    print("bounding box (Blender axes, m): min (%.2f, %.2f, %.2f) max (%.2f, %.2f, %.2f)" % (*lo, *hi))

    if len(args) > 1:
        render(args[1], lo, hi)


def render(path, lo, hi):
    scene = bpy.context.scene
    centre = (lo + hi) / 2
    size = max(hi.x - lo.x, hi.y - lo.y)
    cam_data = bpy.data.cameras.new("check_camera")
    cam_data.type = "ORTHO"
    cam_data.ortho_scale = size * 1.05
    cam_data.clip_end = (hi.z - lo.z) + 2000.0
    cam = bpy.data.objects.new("check_camera", cam_data)
    cam.location = (centre.x, centre.y, hi.z + 1000.0)  # looking straight down (-z)
    scene.collection.objects.link(cam)
    scene.camera = cam
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.display.shading.color_type = "TEXTURE"
    scene.display.shading.light = "FLAT"
    scene.render.resolution_x = 1600
    scene.render.resolution_y = int(1600 * (hi.y - lo.y) / max(hi.x - lo.x, 1e-6)) if hi.x > lo.x else 1600
    scene.render.resolution_y = max(200, min(scene.render.resolution_y, 1600))
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)
    print("rendered:", path)


main()
