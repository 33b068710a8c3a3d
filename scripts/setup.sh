# Sourced by scripts/run and scripts/test: installs what is missing, configures, builds.
# Debian 12 packages only; as root they are installed with apt-get, otherwise the one
# apt-get line that is needed is printed.
set -euo pipefail

GYRO_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
GYRO_BUILD="${GYRO_BUILD:-$GYRO_ROOT/build}"
GYRO_PACKAGES=(cmake g++ make python3 qt6-base-dev qt6-3d-dev qt6-svg-dev libqcustomplot-dev libeigen3-dev libboost-dev
               xvfb xauth libgl1-mesa-dri
               desktop-file-utils appstream dpkg-dev groff-base locales
               qt6-l10n-tools qt6-translations-l10n x11-utils ffmpeg parallel
               openbox xdotool
               pybind11-dev python3-dev python3-numpy python3-pytest
               jupyter-nbconvert python3-ipykernel python3-matplotlib)
# The locale test writes files under a locale with decimal commas.
GYRO_TEST_LOCALE=de_DE

gyro_missing_packages() {
    local pkg
    for pkg in "${GYRO_PACKAGES[@]}"; do
        dpkg-query -W -f='${Status}\n' "$pkg" 2>/dev/null | grep -q "install ok installed" || echo "$pkg"
    done
}

gyro_install() {
    local missing
    missing=$(gyro_missing_packages | tr '\n' ' ')
    [ -z "${missing// /}" ] && return 0
    if [ "$(id -u)" -eq 0 ]; then
        echo "gyrosphere: installing $missing" >&2
        export DEBIAN_FRONTEND=noninteractive
        apt-get update -q >&2
        # shellcheck disable=SC2086
        apt-get install -y -q $missing >&2
    else
        echo "gyrosphere: missing packages; install them with:" >&2
        echo "  sudo apt-get install $missing" >&2
        exit 1
    fi
}

gyro_locale() {
    locale -a 2>/dev/null | grep -qi "^${GYRO_TEST_LOCALE}\.utf-\?8$" && return 0
    if [ "$(id -u)" -eq 0 ]; then
        echo "gyrosphere: generating the ${GYRO_TEST_LOCALE}.UTF-8 locale for the tests" >&2
        localedef -i "$GYRO_TEST_LOCALE" -f UTF-8 "${GYRO_TEST_LOCALE}.UTF-8"
    else
        echo "gyrosphere: the tests need the ${GYRO_TEST_LOCALE}.UTF-8 locale; generate it with:" >&2
        echo "  sudo localedef -i $GYRO_TEST_LOCALE -f UTF-8 ${GYRO_TEST_LOCALE}.UTF-8" >&2
    fi
}

gyro_build() {
    if [ ! -f "$GYRO_BUILD/CMakeCache.txt" ]; then
        cmake -S "$GYRO_ROOT" -B "$GYRO_BUILD" -DCMAKE_BUILD_TYPE="${GYRO_BUILD_TYPE:-Release}" >&2
    fi
    cmake --build "$GYRO_BUILD" -j "$(nproc)" >&2
}

# The core, file and command-line tests again, built with AddressSanitizer and UBSan (scripts/test):
# the target sanitizer_tests builds them, the label sanitizer runs them (tests/CMakeLists.txt).
GYRO_ASAN_BUILD="${GYRO_ASAN_BUILD:-$GYRO_ROOT/build-asan}"
gyro_asan_build() {
    if [ ! -f "$GYRO_ASAN_BUILD/CMakeCache.txt" ]; then
        # The command-line tests load the window's library (--figures) from the Release build.
        cmake -S "$GYRO_ROOT" -B "$GYRO_ASAN_BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGYRO_ASAN=ON \
              -DGYRO_WINDOW_LIBRARY_FROM="$(cd "$GYRO_BUILD" && pwd)" >&2
    fi
    nice -n 19 cmake --build "$GYRO_ASAN_BUILD" -j "$(nproc)" --target sanitizer_tests >&2
}

gyro_install
gyro_locale
gyro_build
