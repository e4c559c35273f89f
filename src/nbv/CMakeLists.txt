# hnav::nbv (thesis ch. 6): next-best-view planning of articulated scenes on OpenGL ES 3.2, each GPU kernel with
# an exact CPU reference. Sources (src/nbv/*.cpp, one concept each):
#   obstacle_map   the scene's floor grid
#   cost_map       Alg. 6.1: inflation cost map by jump flooding; core's EDT as reference
#   shortest_paths Alg. 6.2: Bellman-Ford, changed flag + delayed readback; core's Dijkstra as reference
#   shortest_paths_xfb  Alg. 6.3: Bellman-Ford with transform feedback
#   articulation_states  c(p_prev, p) of eq. 6.1 and the candidate states with their maps
#   cost_map_job   hnav nbv cost-map: a scene file → floor grid, cost map, pictures, JSON
#   bench          Table 6.2: a registry of kernels timed GL beside CPU
#   gl_grid        full-screen grid passes and texture transfers (private)
hnav_module(NAME nbv DEPS hnav::core hnav::gl hnav::scene)
