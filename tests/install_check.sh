#!/usr/bin/env bash
# Installs a build tree into a temporary prefix and uses it the ways a program embedding the
# library would: examples/embed through find_package(ssao), the same main.cpp through
# pkg-config, every installed header compiled on its own (so none includes a header that is
# not installed), and the installed ssao tool. Any failure fails the check.
#   install_check.sh BUILD_DIR [CMAKE]
set -euo pipefail
build=$(cd "$1" && pwd)
cmake=${2:-cmake}
src=$(cd "$(dirname "$0")/.." && pwd)
cxx=${CXX:-g++}
export POCL_CACHE_DIR=${POCL_CACHE_DIR:-$build/pocl-cache}
export SSAO_KERNEL_CACHE=${SSAO_KERNEL_CACHE:-$build/kernel-cache}

work=$(mktemp -d "${TMPDIR:-/tmp}/ssao-install-check.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
step() { echo "== $*"; }

step "install into $prefix"
"$cmake" --install "$build" --prefix "$prefix" >"$work/install.log"
pc=$(find "$prefix" -name ssao.pc)
[ -n "$pc" ] || { echo "no ssao.pc under $prefix" >&2; exit 1; }
libdir=$(dirname "$(dirname "$pc")")
[ -f "$libdir/cmake/ssao/ssaoConfig.cmake" ] && [ -f "$libdir/cmake/ssao/ssaoConfigVersion.cmake" ]
ls "$libdir"/libssao.* >/dev/null
# Exactly the public headers, nothing of host/src or cl/; no installed text names the trees.
diff <(cd "$src/host/include" && ls ssao/*.hpp ssao/*.h | sort) \
  <(cd "$prefix/include" && find . -type f | sed 's|^\./||' | sort)
if grep -rlF -e "$src" -e "$build" "$prefix/include" "$libdir/cmake" "$libdir/pkgconfig"; then
  echo "installed files above refer to the source or build tree" >&2
  exit 1
fi

step "installed tool: ssao devices"
"$prefix/bin/ssao" devices

step "examples/embed through find_package(ssao)"
"$cmake" -S "$src/examples/embed" -B "$work/embed" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON \
  -DCMAKE_CXX_FLAGS="-Werror" >"$work/embed-configure.log" ||
  { cat "$work/embed-configure.log" >&2; exit 1; }
grep -qx "ssao_DIR:PATH=$libdir/cmake/ssao" "$work/embed/CMakeCache.txt" ||
  { echo "find_package(ssao) did not find the installed package:" >&2;
    grep '^ssao_DIR' "$work/embed/CMakeCache.txt" >&2; exit 1; }
"$cmake" --build "$work/embed"
"$work/embed/embed"

step "the same main.cpp through pkg-config"
export PKG_CONFIG_PATH=$libdir/pkgconfig
pcargs=(--cflags --libs ssao)
if [ -f "$libdir/libssao.a" ]; then pcargs=(--static "${pcargs[@]}"); fi
flags=$(pkg-config "${pcargs[@]}")
echo "pkg-config ${pcargs[*]}: $flags"
# shellcheck disable=SC2086  # the flags are words
"$cxx" -std=c++17 -O2 -Wall -Wextra -Werror "$src/examples/embed/main.cpp" -o "$work/embed-pc" \
  $flags -Wl,-rpath,"$libdir"
"$work/embed-pc"

step "examples/c through pkg-config, as C"
# shellcheck disable=SC2086  # the flags are words
"${CC:-cc}" -std=c99 -O2 -Wall -Wextra -Werror "$src/examples/c/main.c" -o "$work/c-api" \
  $flags -lm -Wl,-rpath,"$libdir"
"$work/c-api"

step "examples/engine through pkg-config, as C: the caller's context, queue and buffers"
# shellcheck disable=SC2086
"${CC:-cc}" -std=c99 -O2 -Wall -Wextra -Werror "$src/examples/engine/main.c" -o "$work/engine" \
  $flags -lm -Wl,-rpath,"$libdir"
"$work/engine"

step "each installed header compiles alone, without the OpenCL C++ wrapper"
cflags=$(pkg-config --cflags ssao)
# An <CL/opencl.hpp> that stops the compilation: the public headers need <CL/cl.h> alone.
mkdir -p "$work/no-wrapper/CL"
echo '#error "a public header includes the OpenCL C++ wrapper"' >"$work/no-wrapper/CL/opencl.hpp"
for header in "$prefix"/include/ssao/*.hpp; do
  # shellcheck disable=SC2086
  echo "#include <ssao/$(basename "$header")>" |
    "$cxx" -std=c++17 -fsyntax-only -Wall -Wextra -Werror -x c++ - -I"$work/no-wrapper" $cflags ||
    { echo "ssao/$(basename "$header") does not compile alone from the install" >&2; exit 1; }
done
# shellcheck disable=SC2086
echo "#include <ssao/ssao.h>" | "${CC:-cc}" -std=c99 -fsyntax-only -Wall -Wextra -Werror -x c - $cflags ||
  { echo "ssao/ssao.h does not compile alone as C from the install" >&2; exit 1; }
if [ -f "$libdir/libssao.so" ]; then
  step "a shared libssao exports the public API alone"
  # Every ssao:: function or object it exports (templates of the standard library instantiated
  # on public types aside) must be declared in an installed header.
  exported=$(nm -D --defined-only -C "$libdir/libssao.so" | awk '{ $1 = ""; $2 = ""; print }' |
    grep -E '^ *ssao::' | grep -vE '^ *(std::|ssao::[A-Za-z_]+<)' | sed 's/^ *//' | sort -u)
  [ -n "$exported" ] || { echo "libssao.so exports nothing of ssao::" >&2; exit 1; }
  private=0
  while IFS= read -r symbol; do
    name=${symbol%%(*}                # ssao::Class::member or ssao::function
    name=${name#ssao::}
    first=${name%%::*}                # the class, function or object name
    first=${first%%\[abi:*}          # less a tag of the C++11 ABI
    grep -qE "((class|struct) $first\b|\b$first *[(;=])" "$prefix"/include/ssao/*.hpp ||
      { echo "private: $symbol" >&2; private=1; }
  done <<<"$exported"
  [ "$private" = 0 ] || { echo "libssao.so exports symbols no installed header declares" >&2; exit 1; }
  echo "$(wc -l <<<"$exported") exported ssao:: symbols, all declared in the installed headers"
  # The C API: exactly the functions ssao/ssao.h declares.
  diff <(nm -D --defined-only "$libdir/libssao.so" | awk '$3 ~ /^ssao_/ { print $3 }' | sort) \
    <(grep -oE '\bssao_[a-z_]+ *\(' "$prefix/include/ssao/ssao.h" | tr -d ' (' | sort -u) ||
    { echo "libssao.so's C functions differ from ssao/ssao.h's" >&2; exit 1; }
fi
echo "install check: ok"
