"""Renders the pictures of docs/blender.md with Blender's own renderer
(Workbench), from the scenes the Blender tests build, solved by the add-on:
the bouncing ball of the walkthrough (tests/blender/recipe_scene.py) and the
punching arm (tests/blender/punch_scene.py):

  blender -b --factory-startup --python scripts/render_blender_pictures.py -- BUILD_DIR OUT_DIR

Writes OUT_DIR/blender-ball-<keying>-<frame>.png: the later bounces' contact,
apex and in-between frames, each keying; and OUT_DIR/blender-punch-*.png: the
impact with the armature alone and with the solved deltas, the stretch before
it, and the sculpt object of the impact instance beside the skinned arm."""
import os
import sys

argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
if len(argv) != 2:
    raise SystemExit("usage: blender -b --python render_blender_pictures.py -- BUILD_DIR OUT_DIR")
build, out = (os.path.abspath(a) for a in argv)
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path[:0] = [os.path.join(build, "python"), os.path.join(root, "blender"), os.path.join(root, "tests", "blender")]
os.makedirs(out, exist_ok=True)

import bpy  # noqa: E402
import mathutils  # noqa: E402

import blender_support as bs  # noqa: E402
from punch_scene import build_punch  # noqa: E402
from recipe_scene import BALL_PICTURE_FRAMES, KEYINGS, build_recipe  # noqa: E402

bs.enable_addon()


def look_at(camera, target):
    direction = mathutils.Vector(target) - camera.location
    camera.rotation_euler = direction.to_track_quat("-Z", "Y").to_euler()


def setup_render(scene):
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.render.resolution_x, scene.render.resolution_y = 720, 405
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = False
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGB"
    scene.render.image_settings.compression = 100
    shading = scene.display.shading
    shading.light = "STUDIO"
    shading.color_type = "SINGLE"
    shading.single_color = (0.8, 0.55, 0.35)  # clay, as the viewer draws it
    shading.show_cavity = True
    shading.show_object_outline = True
    scene.display.render_aa = "8"
    world = bpy.data.worlds.new("Backdrop")
    scene.world = world
    world.color = (0.16, 0.16, 0.18)  # the viewer's grey
    camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    scene.collection.objects.link(camera)
    scene.camera = camera
    # From above, slightly in front: the punch swings in Blender's XY plane.
    camera.data.type = "ORTHO"
    camera.data.ortho_scale = 1.9
    camera.location = (0.55, -0.9, 3.5)
    look_at(camera, (0.55, 0.05, 1.0))
    scene.view_settings.view_transform = "Standard"
    return camera


def render(scene, frame, name):
    scene.frame_set(frame)
    scene.render.filepath = os.path.join(out, name)
    bpy.ops.render.render(write_still=True)
    print(f"wrote {scene.render.filepath}")


def render_ball(keying):
    ball = build_recipe(keying)
    scene = bpy.context.scene
    camera = setup_render(scene)
    scene.render.resolution_x, scene.render.resolution_y = 200, 170
    camera.data.ortho_scale = 0.95
    camera.rotation_euler = (1.45, 0.0, 0.0)  # from the front (−Y), a little above the ground
    ground = bpy.data.objects.new("Ground", bpy.data.meshes.new("Ground"))
    ground.data.from_pydata([(-10, -1, 0), (10, -1, 0), (10, 3, 0), (-10, 3, 0)], [], [(0, 1, 2, 3)])
    scene.collection.objects.link(ground)
    scene.display.shading.color_type = "OBJECT"
    ball.color, ground.color = (0.8, 0.55, 0.35, 1.0), (0.45, 0.45, 0.48, 1.0)
    for frame in BALL_PICTURE_FRAMES:
        scene.frame_set(frame)
        x, z = ball.matrix_world.translation.x, ball.matrix_world.translation.z
        camera.location = (x, -5.0, max(z, 0.3) + 0.55)  # follows the ball, the ground in view near it
        render(scene, frame, f"blender-ball-{keying}-{frame}.png")


for keying in KEYINGS:
    render_ball(keying)

arm = build_punch()
scene = bpy.context.scene
camera = setup_render(scene)
mod = arm.modifiers["SquashPose"]
mod.show_render = False
render(scene, 13, "blender-punch-impact-armature-only.png")
mod.show_render = True
render(scene, 13, "blender-punch-impact.png")
render(scene, 10, "blender-punch-stretch.png")

# The impact instance's sculpt object, moved aside, beside the skinned arm at its frame.
layer = arm.squashpose.layers[0]
impact = next(i for i in layer.instances if i.name == "impact")
sculpt = impact.sculpt_object
if sculpt is not None:
    # Shown as Edit shows it; sculpt objects are never rendered, so this picture lets it be.
    layer.active_instance = list(layer.instances).index(impact)
    bpy.context.view_layer.objects.active = arm
    bpy.ops.squashpose.instance_edit()
    sculpt.users_collection[0].hide_render = False
    sculpt.hide_render = False
    sculpt.location.y += 0.45
    mod.show_render = False
    camera.location = (0.65, -0.7, 3.5)
    look_at(camera, (0.65, 0.25, 1.0))
    render(scene, 13, "blender-punch-sculpt.png")
    print("sculpt object:", sculpt.name, [m.type for m in sculpt.modifiers], tuple(sculpt.location))
print("modifiers:", [m.type for m in arm.modifiers], "instances:", [i.name for i in layer.instances])
sys.stdout.flush()
os._exit(0)
