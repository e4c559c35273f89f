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
#   texel_grid     texel grids over each region of interest's UVs (Alg. 6.4's observed texels)
#   information_gain  Alg. 6.4: texels newly seen from a view, by imageStore marking; ray casting as reference
#   panorama, panorama_cpu  Alg. 6.5: cube map → equirectangular panorama with semantic labels; CPU reference
#   utility_map    Alg. 6.6: utility map by integral images over the panoramas; CPU reference
#   planner, planner_options, planner_state, planner_backend  the greedy NBV loop (6.4.6) on GL or CPU back ends
#   planner_impl, planner_fallback  the planner's private state and search; the fallback to witness views
#   view_cull      views that cannot gain a texel (no live region triangle in their frustum), skipped unrendered
#   observable     the texels some camera pose can see (coverage is judged by them), the Fig. 6.5 ground truth
#   plan_job       hnav nbv plan
hnav_module(NAME nbv DEPS hnav::core hnav::gl hnav::scene)
