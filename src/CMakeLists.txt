# One static library per module; dependencies point downward only (docs/architecture.md). Which modules are built
# is decided in the top-level CMakeLists.txt (HNAV_HAVE_<MODULE>).
hnav_module(NAME core
  DEPS Eigen3::Eigen nlohmann_json::nlohmann_json yaml-cpp
  PRIVATE_DEPS PNG::PNG Threads::Threads)
target_compile_definitions(hnav_core PRIVATE HNAV_VERSION="${PROJECT_VERSION}")
if(HNAV_HAVE_VIZ)
  # Pictures, plots, HTML reports and the terminal progress bar (Cairo).
  hnav_module(NAME viz DEPS hnav::core PRIVATE_DEPS PkgConfig::CAIRO)
endif()
if(HNAV_HAVE_TSP)
  # The tour picture (writeTourPicture) is built only with hnav::viz.
  hnav_module(NAME tsp DEPS hnav::core PRIVATE_DEPS PkgConfig::CLP Threads::Threads DRAWING tour_picture)
endif()
if(HNAV_HAVE_EXPLORE)
  hnav_module(NAME explore DEPS hnav::core hnav::tsp hnav::viz PRIVATE_DEPS Threads::Threads)
endif()
if(HNAV_HAVE_FEATURES)
  hnav_module(NAME features DEPS hnav::core hnav::viz opencv_core opencv_imgproc opencv_features2d opencv_calib3d
    PRIVATE_DEPS opencv_imgcodecs)
  # Every vector path of the L*a*b* channels gives the same bits only without fused multiply-adds.
  set_source_files_properties(features/lab_channels.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
endif()
if(HNAV_HAVE_SLAM)
  # RGB-D SLAM and the TUM benchmark's error measures (ch. 4.4–4.5).
  hnav_module(NAME slam DEPS hnav::core hnav::features hnav::viz PRIVATE_DEPS Ceres::ceres opencv_calib3d Threads::Threads)
endif()
if(HNAV_HAVE_ROSBAG)
  add_subdirectory(slam/rosbag)  # hnav_slam_rosbag: TUM rosbags as slam run's frames (ROS 1's rosbag)
endif()
if(HNAV_HAVE_GL)
  hnav_module(NAME gl DEPS hnav::core PkgConfig::GLESV2 PRIVATE_DEPS PkgConfig::EGL)
endif()
if(HNAV_HAVE_SCENE)
  hnav_module(NAME scene DEPS hnav::core hnav::gl PRIVATE_DEPS assimp::assimp embree PkgConfig::URDFDOM PNG::PNG)
endif()
if(HNAV_HAVE_NBV)
  add_subdirectory(nbv)
endif()
if(HNAV_HAVE_DIRECTIONS)
  hnav_module(NAME directions DEPS hnav::core hnav::viz
    PRIVATE_DEPS $<BUILD_INTERFACE:hnav_osmium> EXPAT::EXPAT ZLIB::ZLIB BZip2::BZip2 Ceres::ceres)
endif()
if(HNAV_HAVE_COVERAGE)
  # Covering a known scene with a humanoid's head camera (ch. 5): robot model (KDL, FCL), postures, costs, IRM;
  # scene voxels (OctoMap), candidate views, whole-body checks, set cover (CBC) and the tour (tsp).
  hnav_module(NAME coverage DEPS hnav::core hnav::scene hnav::tsp
                 PRIVATE_DEPS $<BUILD_INTERFACE:hnav_kdl> ${KDL_PARSER_LIBRARY} ${orocos_kdl_LIBRARIES} fcl
                 PkgConfig::URDFDOM SQLite::SQLite3 ${OCTOMAP_LIBRARIES} PkgConfig::CBC)
  target_include_directories(hnav_coverage SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
endif()
if(HNAV_HAVE_DEMO)
  # The demo page composes a section per system that is built; nothing depends on it but the CLI.
  set(demo_deps hnav::core hnav::viz)
  set(demo_excluded "")
  foreach(module tsp explore features slam scene nbv coverage directions)
    string(TOUPPER ${module} upper)
    if(HNAV_HAVE_${upper})
      list(APPEND demo_deps hnav::${module})
    else()
      list(APPEND demo_excluded ${module}_section.cpp)
    endif()
  endforeach()
  hnav_module(NAME demo DEPS ${demo_deps} EXCLUDE ${demo_excluded})
  hnav_have_definitions(hnav_demo PRIVATE)
endif()
