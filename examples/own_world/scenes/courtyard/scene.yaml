# Scene file of the worked example "a user's own world" (examples/own_world/README.md): one static OBJ mesh in
# Blender's axes, the campus scene's sky and sun, no moving objects. Format: simulator/include/gvins/simulator/
# render/scene.h.
name: courtyard
mesh_frame: z_up
sky_radiance: 0.9
sun: {direction_ned: [0.3, -0.5, 0.81], ambient: 0.4, diffuse: 0.6}
static:
  - mesh: courtyard.obj
