# The Debian packages, as Debian splits a library (cpack -G DEB in the build folder, or
# scripts/package.sh, which builds the HTML site first and checks every package with lintian):
#
#   gaitopt          the program, its shared files (share/gaitopt), the man pages
#   libgaitopt-dev   headers, static libraries and the CMake package (find_package(gaitopt))
#   python3-gaitopt  the Python module in Debian's dist-packages
#   gaitopt-doc      the HTML documentation site in /usr/share/doc/gaitopt/html
#
# Every package carries /usr/share/doc/PACKAGE/copyright (packaging/copyright, DEP-5) and the
# Debian changelog (packaging/changelog, gzip -9n). Run-time libraries come from dpkg-shlibdeps.
# What only some commands need is a Recommends or Suggests, never a Depends: plotting (python3,
# matplotlib), videos (ffmpeg), the browser tests and screenshots (chromium), MPI's launcher; the
# command that needs a missing one names the package.
set(GAITOPT_HOMEPAGE "" CACHE STRING
  "The project's public address, for the packages' Homepage field (none recorded yet)")
# The packages' Maintainer and the changelog's signature. The default's host is RFC 2606's
# reserved .invalid: no address is recorded yet, and a package published for others names a
# working one with -DGAITOPT_MAINTAINER="Name <address>".
set(GAITOPT_MAINTAINER "gaitopt developers <maintainers@gaitopt.invalid>" CACHE STRING
  "The packages' Maintainer field: Name <address>")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME gaitopt)
set(CPACK_PACKAGE_VENDOR "gaitopt developers")
set(CPACK_PACKAGE_CONTACT "${GAITOPT_MAINTAINER}")
# No CPACK_PACKAGE_DESCRIPTION_SUMMARY: CPack would put it before every package's own synopsis
# (the first line of CPACK_DEBIAN_<COMPONENT>_DESCRIPTION below).
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev python doc)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
if(GAITOPT_HOMEPAGE)
  set(CPACK_DEBIAN_PACKAGE_HOMEPAGE ${GAITOPT_HOMEPAGE})
endif()
set(gaitopt_exact "(= ${PROJECT_VERSION})")

# gaitopt: libjs-three and libjs-chart.js are inlined into the viewer and report pages as they
# are written, so they are dependencies; the rest serves single commands.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME gaitopt)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "libjs-three, libjs-chart.js")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "python3, python3-matplotlib, python3-numpy, ffmpeg")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SUGGESTS "gaitopt-doc, python3-gaitopt, openmpi-bin, chromium")
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION
  "fair, reproducible optimizer comparisons on a simulated robot's gait
The gait of a symmetrical three-legged robot (an ODE simulation, 65 normalized
parameters) as a black-box objective, and 49 optimizers (a steady-state GA,
CMA-ES, xNES, SNES, pagmo2, NLopt, Ceres) run on it under exactly the same
evaluation budget: resumable campaigns with statistics, plots, a report page,
a 3-D viewer of the walk, a shipped reference field and benchmark suite, robot
instances, robust and two-objective gaits, sensitivity and calibration.")

# libgaitopt-dev: find_package(gaitopt) needs pkg-config and the -dev packages of every library
# the static libraries use (cmake/gaitoptConfig.cmake.in finds each).
set(CPACK_DEBIAN_DEV_PACKAGE_NAME libgaitopt-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
  "gaitopt ${gaitopt_exact}, cmake, pkg-config, libode-dev, libeigen3-dev, libnlopt-cxx-dev, libceres-dev, libpagmo-dev, nlohmann-json3-dev, libboost-dev, libboost-program-options-dev, zlib1g-dev")
set(CPACK_DEBIAN_DEV_DESCRIPTION
  "gaitopt's C++ libraries: the gait objective, optimizers and campaigns
The headers, static libraries and CMake package of gaitopt
(find_package(gaitopt), then gaitopt::objective, gaitopt::optimizers,
gaitopt::results, gaitopt::experiments): the simulated gait as a Problem
with an exact evaluation budget, the optimizer interface and registry, the
records and their statistics, and campaigns, for C++ code that brings its
own optimizer or objective.")

# python3-gaitopt: the module built against Debian's python3.
set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-gaitopt)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "gaitopt ${gaitopt_exact}, python3, python3-numpy")
set(CPACK_DEBIAN_PYTHON_DESCRIPTION
  "gaitopt's Python module: the gait objective and campaigns from Python
import gaitopt: the simulated three-legged robot's gait (and gait2, the test
functions) as a problem with an exact evaluation budget, campaigns, the
reference field and suite, and your own optimizer, a Python function, run in
a campaign beside the built-in ones.")

# gaitopt-doc: the site scripts/docs.sh builds into build/docs/html (absent: an empty package is
# refused by scripts/package.sh).
set(CPACK_DEBIAN_DOC_PACKAGE_NAME gaitopt-doc)
set(CPACK_DEBIAN_DOC_PACKAGE_SECTION doc)
set(CPACK_DEBIAN_DOC_PACKAGE_ARCHITECTURE all)
set(CPACK_DEBIAN_DOC_PACKAGE_DEPENDS "libjs-sphinxdoc")
set(CPACK_DEBIAN_DOC_DESCRIPTION
  "gaitopt's documentation: the HTML site
Getting started, the commands, the records, the optimizers, the analysis and
the findings pages, and the API reference of gaitopt's C++ libraries, in
/usr/share/doc/gaitopt/html.")
install(DIRECTORY ${PROJECT_BINARY_DIR}/docs/html/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/html
  COMPONENT doc OPTIONAL PATTERN ".buildinfo" EXCLUDE PATTERN ".doctrees" EXCLUDE)
# Sphinx's own scripts, jQuery and underscore as Debian's libjs-sphinxdoc ships them (what
# dh_sphinxdoc does): each file of the site's _static that is byte-identical to libjs-sphinxdoc's
# becomes a link to it; a file that differs stays (a newer Sphinx than Debian's).
install(CODE "
  set(installed \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DOCDIR}/html/_static\")
  set(static \"\$ENV{DESTDIR}\${installed}\")
  file(GLOB scripts RELATIVE \"\${static}\" \"\${static}/*.js\")
  foreach(js \${scripts})
    set(debian /usr/share/javascript/sphinxdoc/1.0/\${js})
    if(EXISTS \${debian})
      file(SHA256 \${debian} theirs)
      file(SHA256 \"\${static}/\${js}\" ours)
      if(theirs STREQUAL ours)
        file(REMOVE \"\${static}/\${js}\")
        file(RELATIVE_PATH target \"\${installed}\" \${debian})
        file(CREATE_LINK \${target} \"\${static}/\${js}\" SYMBOLIC)
      endif()
    endif()
  endforeach()" COMPONENT doc)

# /usr/share/doc/PACKAGE/{copyright,changelog.gz} in every package.
set(gaitopt_changelog ${PROJECT_BINARY_DIR}/packaging/changelog.gz)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/packaging)
configure_file(${PROJECT_SOURCE_DIR}/packaging/changelog.in ${PROJECT_BINARY_DIR}/packaging/changelog
  @ONLY)
execute_process(COMMAND gzip -9nc ${PROJECT_BINARY_DIR}/packaging/changelog
  OUTPUT_FILE ${gaitopt_changelog} RESULT_VARIABLE gaitopt_gzip)
if(NOT gaitopt_gzip EQUAL 0)
  message(FATAL_ERROR "gzip -9n packaging/changelog failed (${gaitopt_gzip})")
endif()
foreach(component runtime dev python doc)
  string(TOUPPER ${component} upper)
  set(package ${CPACK_DEBIAN_${upper}_PACKAGE_NAME})
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/copyright ${gaitopt_changelog}
    DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/${package} COMPONENT ${component})
endforeach()
include(CPack)
