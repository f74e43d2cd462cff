# Every third-party library kitchensim uses, as imported targets. Package names for installing
# them live only in scripts/install-deps.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d video)
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# Double-precision Bullet: link poses must agree with the Eigen kinematics to 1e-6.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)

# Third-party headers are included as system headers so that -Werror applies to our code only.
foreach(tgt PkgConfig::BULLET PkgConfig::FUZZYLITE PkgConfig::URDFDOM PkgConfig::SNDFILE)
  get_target_property(dirs ${tgt} INTERFACE_INCLUDE_DIRECTORIES)
  if(dirs)
    set_target_properties(${tgt} PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${dirs}")
  endif()
endforeach()
