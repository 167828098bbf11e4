#!/usr/bin/env bash
# Build and cache SDCC 4.2.0 with only the pic16 (PIC18) port, from Debian's
# own source package, plus the host tools the firmware needs (gputils, gpsim).
#
#   firmware/tools/build-sdcc.sh          # install into ${HARMONAV_SDCC_PREFIX:-/opt/harmonav-sdcc}
#   firmware/tools/build-sdcc.sh --check  # exit 0 if the cached toolchain is usable, 1 if not
#   firmware/tools/build-sdcc.sh --test-deps  # only install the host test tools
#                                             # (clang + libFuzzer runtime, gpsim, python3)
#
# Idempotent: when the prefix already holds a working pic16 sdcc and gputils and
# gpsim are installed, it returns in well under a second.  Debian's binary sdcc
# package is built without the pic16 port, hence this build.
set -euo pipefail

PREFIX="${HARMONAV_SDCC_PREFIX:-/opt/harmonav-sdcc}"
SDCC_VERSION="4.2.0"
STAMP="$PREFIX/.harmonav-sdcc-${SDCC_VERSION}-pic16"
JOBS="${HARMONAV_SDCC_JOBS:-2}"
APT_PACKAGES=(gputils gpsim build-essential bison flex libboost-dev texinfo zlib1g-dev dpkg-dev)

log() { printf 'build-sdcc: %s\n' "$*" >&2; }

toolchain_ok() {
    [[ -f "$STAMP" && -x "$PREFIX/bin/sdcc" ]] || return 1
    command -v gpasm >/dev/null && command -v gplink >/dev/null && command -v gplib >/dev/null \
        && command -v gpsim >/dev/null || return 1
    [[ -f "$PREFIX/share/sdcc/lib/pic16/libc18f.lib" ]] || return 1
    "$PREFIX/bin/sdcc" -mpic16 --version >/dev/null 2>&1 || return 1
}

if [[ "${1:-}" == "--check" ]]; then
    toolchain_ok && exit 0 || exit 1
fi

SUDO=""
if [[ $(id -u) -ne 0 ]] && command -v sudo >/dev/null; then SUDO="sudo"; fi

if [[ "${1:-}" == "--test-deps" ]]; then
    exec 9>"${TMPDIR:-/tmp}/harmonav-sdcc.lock"
    command -v flock >/dev/null && flock 9
    need=()
    for p in clang libclang-rt-14-dev gpsim python3; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
    done
    if [[ ${#need[@]} -gt 0 ]]; then
        log "installing ${need[*]}"
        $SUDO apt-get update -qq
        $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" >/dev/null
    fi
    exit 0
fi

if toolchain_ok; then
    exit 0
fi

# One build at a time (parallel ctest / make runs): wait for a running one,
# then look again.
LOCK="${TMPDIR:-/tmp}/harmonav-sdcc.lock"
exec 9>"$LOCK"
if command -v flock >/dev/null; then
    flock 9
    if toolchain_ok; then
        exit 0
    fi
fi

if [[ $(id -u) -ne 0 && -z "$SUDO" ]]; then
    log "need root (or sudo) to install packages and write $PREFIX"; exit 1
fi

missing=()
for p in "${APT_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# A deb-src entry copying the URIs of the Debian entry already configured here
# (the same helper tools/build-opencv uses).
# shellcheck source=tools/debian-source.sh
. "$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/tools/debian-source.sh"
need_update=0
harmonav_add_deb_src || need_update=1
if [[ ${#missing[@]} -gt 0 || $need_update -eq 1 ]]; then
    log "apt-get update"
    $SUDO apt-get update -qq
fi
if [[ ${#missing[@]} -gt 0 ]]; then
    log "installing ${missing[*]}"
    $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
fi

WORK=$(mktemp -d "${TMPDIR:-/tmp}/harmonav-sdcc.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"
log "fetching Debian source package sdcc into $WORK"
if ! apt-get source --download-only sdcc >/dev/null 2>apt-source.err; then
    $SUDO apt-get update -qq
    apt-get source --download-only sdcc >/dev/null
fi
dsc=$(ls sdcc_*.dsc | head -1)
case "$dsc" in
    sdcc_${SDCC_VERSION}*) ;;
    *) log "warning: source package is $dsc, expected $SDCC_VERSION" ;;
esac
dpkg-source --no-check -x "$dsc" src >/dev/null
cd src

# The Debian source drops device/non-free; the pic16 library Makefiles depend on
# two of its .ac files (only to regenerate configure). Empty, old stubs keep make
# from re-running automake.
mkdir -p device/non-free/lib/pic16
for f in supported-devices.ac processors.ac; do
    [[ -f device/non-free/lib/pic16/$f ]] || { : > device/non-free/lib/pic16/$f; touch -d '2000-01-01' device/non-free/lib/pic16/$f; }
done
# Upstream ships device/lib/pic16/config.h.in older than its configure.ac, which
# would make the library build call autoheader; it is up to date, so touch it.
touch device/lib/pic16/config.h.in

ports=(mcs51 z80 z180 r2k r2ka r3ka sm83 tlcs90 ez80_z80 z80n ds390 ds400 pic14 hc08 s08 stm8 pdk13 pdk14 pdk15 pdk16 mos6502 mos65c02)
disable=()
help=$(./configure --help)
for p in "${ports[@]}"; do
    grep -q -- "--disable-$p-port" <<<"$help" && disable+=("--disable-$p-port")
done
log "configure (pic16 port only) -> $PREFIX"
./configure --prefix="$PREFIX" "${disable[@]}" --disable-ucsim --disable-non-free \
    --disable-sdcdb >configure.log 2>&1 || { tail -40 configure.log; exit 1; }
log "make -j$JOBS (a few minutes)"
make -j"$JOBS" >make.log 2>&1 || { tail -60 make.log; exit 1; }
$SUDO make install >install.log 2>&1 || { tail -40 install.log; exit 1; }
$SUDO touch "$STAMP"
if toolchain_ok; then
    log "ok: $("$PREFIX/bin/sdcc" --version | head -1)"
else
    log "installed, but the toolchain check failed"; exit 1
fi
