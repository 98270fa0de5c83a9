# Compiler settings applied to every target of our own code (not to third-party code).
function(gvins_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror -Werror=deprecated-declarations)
  if(GVINS_SANITIZE)
    # GCC's flow-based -Wmaybe-uninitialized gives false positives on instrumented code (e.g. copying a
    # std::optional<Eigen::Vector3d> member); the release build keeps it as an error, so nothing is lost.
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined -Wno-maybe-uninitialized)
    # Eigen assumes nothing of malloc's alignment under AddressSanitizer and then allocates with its own aligned
    # malloc (a pointer offset into the block), while the uninstrumented libceres, compiled with plain malloc/free
    # for the same Eigen templates, frees what our code allocated: "bad-free" in Eigen's sparse Cholesky. glibc's
    # and ASan's malloc both align to 16 bytes, which is all Eigen needs here (SSE2, EIGEN_MAX_ALIGN_BYTES 16), so
    # our code uses plain malloc as libceres does.
    target_compile_definitions(${target} PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# Sources of a library folder: every .cpp under src/. New files are picked up at the next build.
function(gvins_glob_sources out_var folder)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${folder}/src/*.cpp")
  set(${out_var} ${sources} PARENT_SCOPE)
endfunction()

# A library of one folder: <folder>/src/*.cpp with public headers in <folder>/include.
# Visibility between folders follows target_link_libraries only (no shared include root).
# gvins_<name> is also gvins::<name>, the name an installed package gives it (cmake/GvinsInstall.cmake), so code
# may link either; the headers are found in <folder>/include in the build tree and in include/ when installed.
function(gvins_add_library target folder)
  gvins_glob_sources(sources ${folder})
  list(FILTER sources EXCLUDE REGEX ".*/src/main\\.cpp$")
  add_library(${target} STATIC ${sources})
  string(REGEX REPLACE "^gvins_" "" export_name ${target})
  add_library(gvins::${export_name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${folder}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)  # the headers are C++20; consumers inherit it
  gvins_target_defaults(${target})
endfunction()
