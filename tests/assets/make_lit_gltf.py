# Makes tests/assets/lit-box.glb with Blender's own glTF exporter (Debian's
# blender 3.4, default photometric lighting mode), the asset the import test
# reads: a 4 × 4 floor ("floor", albedo 0.5) and a unit box ("box", red,
# albedo (0.8, 0.1, 0.1)) on it, a 3 W/m² sun 60° up, and a camera ("view",
# 40° vertical field of view, 3:2) looking at the box. Run from the project root:
#   blender -b --factory-startup --python tests/assets/make_lit_gltf.py
import math
import os

import bpy

bpy.ops.wm.read_factory_settings(use_empty=True)


def material(name, rgb):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    bsdf = m.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (*rgb, 1.0)
    bsdf.inputs["Metallic"].default_value = 0.0
    return m


bpy.ops.mesh.primitive_plane_add(size=4.0, location=(0.0, 0.0, 0.0))
floor = bpy.context.active_object
floor.name = "floor"
floor.data.materials.append(material("floor", (0.5, 0.5, 0.5)))

bpy.ops.mesh.primitive_cube_add(size=1.0, location=(0.0, 0.0, 0.5))
box = bpy.context.active_object
box.name = "box"
box.data.materials.append(material("red", (0.8, 0.1, 0.1)))

# Blender is z-up; the exporter turns it y-up. The sun shines down its local −Z:
# tilted 30° from straight down, it stands 60° above the horizon.
sun_data = bpy.data.lights.new("sun", type="SUN")
sun_data.energy = 3.0  # W/m²
sun = bpy.data.objects.new("sun", sun_data)
sun.rotation_euler = (math.radians(30.0), 0.0, 0.0)
bpy.context.collection.objects.link(sun)

camera_data = bpy.data.cameras.new("view")
camera_data.sensor_fit = "VERTICAL"
camera_data.angle_y = math.radians(40.0)
camera = bpy.data.objects.new("view", camera_data)
camera.location = (0.0, -6.0, 3.0)
camera.rotation_euler = (math.radians(65.0), 0.0, 0.0)
bpy.context.collection.objects.link(camera)
bpy.context.scene.render.resolution_x = 600
bpy.context.scene.render.resolution_y = 400

out = os.path.join(os.getcwd(), "tests", "assets", "lit-box.glb")
bpy.ops.export_scene.gltf(filepath=out, export_format="GLB", export_lights=True, export_cameras=True)
print("wrote", out)
