# One static library per module; dependencies point downward only (docs/architecture.md).
hnav_module(NAME core
  DEPS Eigen3::Eigen nlohmann_json::nlohmann_json yaml-cpp
  PRIVATE_DEPS PNG::PNG Threads::Threads)
target_compile_definitions(hnav_core PRIVATE HNAV_VERSION="${PROJECT_VERSION}" HNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Pictures, plots, HTML reports and the terminal progress bar (Cairo).
hnav_module(NAME viz DEPS hnav::core PRIVATE_DEPS PkgConfig::CAIRO)
hnav_module(NAME tsp DEPS hnav::core PRIVATE_DEPS hnav::viz PkgConfig::CLP Threads::Threads)
hnav_module(NAME explore DEPS hnav::core hnav::tsp hnav::viz)
hnav_module(NAME features DEPS hnav::core hnav::viz opencv_core opencv_imgproc opencv_features2d opencv_calib3d
  PRIVATE_DEPS opencv_imgcodecs)
# Every vector path of the L*a*b* channels gives the same bits only without fused multiply-adds.
set_source_files_properties(features/lab_channels.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
hnav_module(NAME gl DEPS hnav::core PkgConfig::GLESV2 PRIVATE_DEPS PkgConfig::EGL)
hnav_module(NAME scene DEPS hnav::core hnav::gl PRIVATE_DEPS assimp::assimp embree PkgConfig::URDFDOM PNG::PNG)
hnav_module(NAME directions DEPS hnav::core hnav::viz PRIVATE_DEPS hnav_osmium Ceres::ceres)
# The demo page composes every system; nothing depends on it but the CLI.
hnav_module(NAME demo DEPS hnav::core hnav::viz hnav::tsp hnav::explore hnav::features hnav::scene hnav::directions)
