# Makes tests/assets/emissive-cylinder.glb with Blender's own glTF exporter
# (Debian's blender 3.4), the asset the emitter comparison test renders in
# every backend: a 4 × 4 diffuse floor and an emissive cylinder (radius 0.3,
# height 1, 32 sides, standing on the floor; emission colour (1, 0.8, 0.5) at
# strength 1, so emissiveFactor (1, 0.8, 0.5)). Run from the project root:
#   blender -b --factory-startup --python tests/assets/make_emitter_gltf.py
import os

import bpy

bpy.ops.wm.read_factory_settings(use_empty=True)

floor_material = bpy.data.materials.new("floor")
floor_material.use_nodes = True
floor_material.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0.7, 0.7, 0.7, 1.0)

glow = bpy.data.materials.new("glow")
glow.use_nodes = True
bsdf = glow.node_tree.nodes["Principled BSDF"]
bsdf.inputs["Base Color"].default_value = (0.0, 0.0, 0.0, 1.0)
bsdf.inputs["Emission"].default_value = (1.0, 0.8, 0.5, 1.0)
bsdf.inputs["Emission Strength"].default_value = 1.0

bpy.ops.mesh.primitive_plane_add(size=4.0, location=(0.0, 0.0, 0.0))
floor = bpy.context.active_object
floor.name = "floor"
floor.data.materials.append(floor_material)

# Blender is z-up; the exporter turns it y-up (+Y up in glTF).
bpy.ops.mesh.primitive_cylinder_add(vertices=32, radius=0.3, depth=1.0, location=(0.0, 0.0, 0.5))
lamp = bpy.context.active_object
lamp.name = "lamp"
lamp.data.materials.append(glow)

out = os.path.join(os.getcwd(), "tests", "assets", "emissive-cylinder.glb")
bpy.ops.export_scene.gltf(filepath=out, export_format="GLB", export_lights=False, export_cameras=False)
print("wrote", out)
