# Makes scenes/assets/suzanne.glb with Blender's own glTF exporter (Debian's
# blender 3.4, default photometric lighting mode): the "bring your own asset"
# example of the README. Suzanne in red metal (metallic 1, roughness 0.3), a
# glossy green sphere (metallic 0, roughness 0.2), an emissive cylinder
# (strength 5, exported with KHR_materials_emissive_strength), a ground of
# roughness 0.8 with scenes/textures/checker.png as its base colour, tiled 4 × 4
# by a Mapping node (exported as KHR_texture_transform), a 3 W/m² sun 50° up and a camera ("view", 35° vertical
# field of view, 16:9). Run from the project root:
#   blender -b --factory-startup --python scenes/assets/make_suzanne_gltf.py
import math
import os

import bpy

bpy.ops.wm.read_factory_settings(use_empty=True)


def material(name, rgb, metallic, roughness, emission=None, strength=0.0):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    bsdf = m.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (*rgb, 1.0)
    bsdf.inputs["Metallic"].default_value = metallic
    bsdf.inputs["Roughness"].default_value = roughness
    if emission is not None:
        bsdf.inputs["Emission"].default_value = (*emission, 1.0)
        bsdf.inputs["Emission Strength"].default_value = strength
    return m


def smooth(obj):
    for polygon in obj.data.polygons:
        polygon.use_smooth = True


bpy.ops.mesh.primitive_plane_add(size=8.0, location=(0.0, 0.0, 0.0))
ground = bpy.context.active_object
ground.name = "ground"
checker = material("ground", (1.0, 1.0, 1.0), 0.0, 0.8)
nodes, links = checker.node_tree.nodes, checker.node_tree.links
image = nodes.new("ShaderNodeTexImage")
image.image = bpy.data.images.load(os.path.join(os.getcwd(), "scenes", "textures", "checker.png"))
mapping = nodes.new("ShaderNodeMapping")
mapping.inputs["Scale"].default_value = (4.0, 4.0, 1.0)
uv = nodes.new("ShaderNodeTexCoord")
links.new(uv.outputs["UV"], mapping.inputs["Vector"])
links.new(mapping.outputs["Vector"], image.inputs["Vector"])
links.new(image.outputs["Color"], nodes["Principled BSDF"].inputs["Base Color"])
ground.data.materials.append(checker)

bpy.ops.mesh.primitive_monkey_add(size=1.4, location=(0.0, 0.0, 0.9))
suzanne = bpy.context.active_object
suzanne.name = "suzanne"
suzanne.rotation_euler = (math.radians(-20.0), 0.0, 0.0)
modifier = suzanne.modifiers.new("subdivision", "SUBSURF")
modifier.levels = 1
smooth(suzanne)
suzanne.data.materials.append(material("red_metal", (0.9, 0.15, 0.1), 1.0, 0.3))

bpy.ops.mesh.primitive_uv_sphere_add(radius=0.5, location=(1.6, 0.4, 0.5), segments=48, ring_count=24)
sphere = bpy.context.active_object
sphere.name = "sphere"
smooth(sphere)
sphere.data.materials.append(material("green_gloss", (0.1, 0.6, 0.15), 0.0, 0.2))

bpy.ops.mesh.primitive_cylinder_add(radius=0.25, depth=1.2, location=(-1.6, 0.5, 0.6), vertices=32)
cylinder = bpy.context.active_object
cylinder.name = "lamp"
cylinder.data.materials.append(material("glow", (0.0, 0.0, 0.0), 0.0, 1.0, (1.0, 0.7, 0.3), 5.0))

# Blender is z-up; the exporter turns it y-up. The sun shines down its local −Z:
# tilted 40° from straight down, it stands 50° above the horizon.
sun_data = bpy.data.lights.new("sun", type="SUN")
sun_data.energy = 3.0  # W/m²
sun = bpy.data.objects.new("sun", sun_data)
sun.rotation_euler = (math.radians(40.0), 0.0, math.radians(30.0))
bpy.context.collection.objects.link(sun)

camera_data = bpy.data.cameras.new("view")
camera_data.sensor_fit = "VERTICAL"
camera_data.angle_y = math.radians(35.0)
camera = bpy.data.objects.new("view", camera_data)
camera.location = (0.0, -6.5, 2.6)
camera.rotation_euler = (math.radians(72.0), 0.0, 0.0)
bpy.context.collection.objects.link(camera)
bpy.context.scene.render.resolution_x = 640
bpy.context.scene.render.resolution_y = 360

out = os.path.join(os.getcwd(), "scenes", "assets", "suzanne.glb")
# Tangents too: Blender computes them with MikkTSpace, which glTF 2.0 names for
# generated ones, so tests/common/tangents_mikktspace_test.cpp can hold
# duorender's generation against them.
bpy.ops.export_scene.gltf(filepath=out, export_format="GLB", export_lights=True, export_cameras=True,
                          export_apply=True, export_tangents=True)
print("wrote", out)
