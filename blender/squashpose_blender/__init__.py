"""squashpose for Blender: pose-space squash and stretch on the active mesh
(the cage), solved by the squashpose C++ core, played back by plain Blender
data (a Geometry Nodes modifier and keys) that needs no add-on."""
bl_info = {
    "name": "SquashPose",
    "author": "squashpose",
    "version": (0, 1, 0),  # the zip's is CMake's project version (blender/set_addon_version.cmake)
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > SquashPose; File > Import/Export > squashpose scene",
    "description": "Pose-space squash and stretch: sculpt pose instances on an animated cage",
    "category": "Animation",
}

import bpy  # noqa: E402

from . import handlers, operators, properties, ui  # noqa: E402

MODULES = (properties, operators, ui, handlers)


def register():
    for m in MODULES:
        m.register()


def unregister():
    for m in reversed(MODULES):
        m.unregister()
