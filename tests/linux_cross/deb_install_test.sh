#!/usr/bin/env bash
# The Debian package of a Linux board installed into a fresh Debian root.
#  1. cross-builds hins-fw and hins-tlm for the toolchain's target in a fresh folder and makes the
#     package with cpack (platform/linux/packaging);
#  2. checks its control data (architecture, dependencies, conffiles, maintainer scripts);
#  3. debootstraps a fresh Debian 12 root (minbase and systemd, as on a board's image, from the
#     mirror this machine's apt uses),
#     adds the target architecture there (multiarch) and installs the package with apt, which
#     brings its dependencies from the mirror and runs its postinst (user, groups, unit enabled);
#  4. checks that its files and unit are where README.md and the package's README.Debian say,
#     the unit passes `systemd-analyze verify`, and the installed binaries run under qemu-user
#     on the root's own target libraries: `hins-fw --board /etc/hins/board.toml --check` fails
#     naming the board's absent devices, one line each;
#  5. purges it: files, unit enablement and /var/lib/hins gone.
# Usage: deb_install_test.sh <cmake> <generator> <source dir> <work dir> <toolchain file>
# Needs root (debootstrap, chroot) and the network to the Debian mirror; exits 77 (the test's
# SKIP_RETURN_CODE) when root, debootstrap, the cross compiler or qemu-user is missing.
# HINS_DEBIAN_MIRROR overrides the mirror; HINS_KEEP_TEST_OUTPUT=1 keeps the root.
set -euo pipefail
cmake_bin=$1 generator=$2 src=$3 work=$4 toolchain=$5

triplet=$(sed -n 's/^set(HINS_CROSS_TRIPLET \(.*\))$/\1/p' "$toolchain")
qemu_name=$(sed -n 's/^set(HINS_QEMU_NAME \(.*\))$/\1/p' "$toolchain")
qemu=$(command -v "$qemu_name-static" || command -v "$qemu_name" || true)
skip() { echo "SKIPPED: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "needs root (debootstrap, chroot)"
command -v debootstrap >/dev/null 2>&1 || skip "debootstrap not installed (toolchain/setup.sh)"
command -v "$triplet-g++" >/dev/null 2>&1 || skip "$triplet-g++ not installed (toolchain/setup.sh)"
[ -n "$qemu" ] || skip "$qemu_name not installed (toolchain/setup.sh: qemu-user-static)"

fail() { echo "FAIL: $*" >&2; exit 1; }
step() { echo "== $(date +%T) $*"; }
root=$work/root
cleanup() {
  if [ "${HINS_KEEP_TEST_OUTPUT:-0}" != 1 ]; then rm -rf "$root"; fi
}
trap cleanup EXIT

# 1. the package
step "cross build of hins-fw and hins-tlm ($triplet) and cpack"
unset CFLAGS CXXFLAGS CPPFLAGS LDFLAGS
build=$work/build
rm -rf "$build" "$root"
mkdir -p "$work"
"$cmake_bin" -S "$src" -B "$build" -G "$generator" -DCMAKE_TOOLCHAIN_FILE="$toolchain" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_SKIP_INSTALL_ALL_DEPENDENCY=ON >"$work/configure.log"
"$cmake_bin" --build "$build" --target hins-fw hins-tlm -j2 >"$work/build.log" ||
  { tail -50 "$work/build.log"; fail "cross build"; }
(cd "$build" && cpack -G DEB >"$work/cpack.log") || { cat "$work/cpack.log"; fail "cpack"; }
deb=$(ls "$build"/hins_*.deb)
echo "package: $(basename "$deb")"

# 2. control data
step "control data"
arch=$(dpkg-deb -f "$deb" Architecture)
depends=$(dpkg-deb -f "$deb" Depends)
echo "Architecture: $arch"; echo "Depends: $depends"
case "$triplet" in
  aarch64-linux-gnu) [ "$arch" = arm64 ] || fail "Architecture $arch, expected arm64" ;;
  arm-linux-gnueabihf) [ "$arch" = armhf ] || fail "Architecture $arch, expected armhf" ;;
esac
for d in libc6 libstdc++6 libgpiod2 adduser; do
  grep -qw "$d" <<<"$depends" || fail "Depends lacks $d"
done
ctl=$work/control
rm -rf "$ctl"; dpkg-deb -e "$deb" "$ctl"
for f in postinst prerm postrm conffiles; do [ -f "$ctl/$f" ] || fail "no $f in the package"; done
grep -qx /etc/hins/board.toml "$ctl/conffiles" || fail "/etc/hins/board.toml is not a conffile"
dpkg-deb -c "$deb" | sed 's/^/  /'

# 3. a fresh Debian root, the package installed with apt
mirror=${HINS_DEBIAN_MIRROR:-}
if [ -z "$mirror" ]; then
  # The first Debian archive URI of this machine's apt sources (deb822 or one-line format).
  mirror=$(cat /etc/apt/sources.list.d/*.sources 2>/dev/null |
           awk '/^URIs:/ {print $2}' | grep -v security | head -n1 || true)
  [ -n "$mirror" ] || mirror=$(grep -hE '^deb ' /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null |
                               awk '{print $2}' | grep -v security | head -n1 || true)
fi
[ -n "$mirror" ] || fail "no Debian mirror in /etc/apt/sources.list* (set HINS_DEBIAN_MIRROR)"
suite=$(. /etc/os-release && echo "$VERSION_CODENAME")
step "debootstrap --variant=minbase --include=systemd $suite (the apt sources' mirror)"
debootstrap --variant=minbase --include=systemd "$suite" "$root" "$mirror" >"$work/debootstrap.log" 2>&1 ||
  { tail -20 "$work/debootstrap.log"; fail "debootstrap"; }
in_root() { chroot "$root" env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin DEBIAN_FRONTEND=noninteractive "$@"; }
step "apt-get install ./$(basename "$deb") into the root ($arch through multiarch)"
if [ "$arch" != "$(in_root dpkg --print-architecture)" ]; then in_root dpkg --add-architecture "$arch"; fi
cp "$deb" "$root/tmp/"
in_root apt-get update -qq
in_root apt-get install -y -qq --no-install-recommends "/tmp/$(basename "$deb")" >"$work/install.log" 2>&1 ||
  { tail -30 "$work/install.log"; fail "apt-get install"; }
in_root dpkg-query -W -f='${Status} ${Version}\n' hins | grep -q "install ok installed" || fail "hins not installed"

# 4. where the docs say
step "files, user, unit"
for f in /usr/bin/hins-fw /usr/bin/hins-tlm /etc/hins/board.toml /etc/hins/reference-firmware.toml \
         /lib/systemd/system/hins-fw.service /lib/udev/rules.d/60-hins.rules \
         /usr/share/doc/hins/README.Debian /usr/share/doc/hins/hins.dbc; do
  [ -e "$root$f" ] || fail "$f missing after install"
  echo "  $f"
done
cmp -s "$src/platform/linux/boards/reference.toml" "$root/etc/hins/board.toml" ||
  fail "/etc/hins/board.toml is not the reference board's file"
groups=$(in_root id -nG hins) || fail "no user hins"
echo "  user hins, groups: $groups"
for g in spi gpio dialout; do grep -qw "$g" <<<"$groups" || fail "hins is not in group $g"; done
[ -L "$root/etc/systemd/system/multi-user.target.wants/hins-fw.service" ] || fail "hins-fw.service not enabled"
unit=$root/lib/systemd/system/hins-fw.service
for k in 'Restart=on-failure' 'WatchdogSec=' 'CPUSchedulingPolicy=fifo' 'Type=notify' 'User=hins' \
         'SupplementaryGroups=spi gpio dialout' 'DeviceAllow=char-spi rw' 'DeviceAllow=char-gpiochip rw'; do
  grep -q "^$k" "$unit" || fail "unit lacks $k"
done
if command -v systemd-analyze >/dev/null 2>&1; then
  # Against the root's own units and binaries.
  systemd-analyze verify --root="$root" /lib/systemd/system/hins-fw.service ||
    fail "systemd-analyze verify rejects hins-fw.service"
  echo "  systemd-analyze verify: clean"
fi

step "the installed binaries under $(basename "$qemu") on the root's libraries"
"$qemu" -L "$root" "$root/usr/bin/hins-tlm" --help >/dev/null || fail "hins-tlm --help"
set +e
check_out=$(cd "$root/etc/hins" && "$qemu" -L "$root" "$root/usr/bin/hins-fw" --board "$root/etc/hins/board.toml" --check 2>&1)
check_rc=$?
set -e
echo "$check_out" | sed 's/^/  hins-fw --check: /'
[ "$check_rc" -eq 1 ] || fail "hins-fw --check on a desk (no devices) exited $check_rc, expected 1"
missing=$(grep -c "missing device" <<<"$check_out" || true)
[ "$missing" -ge 7 ] || fail "hins-fw --check named $missing missing devices, expected one line per absent device (>= 7)"

# 5. purge
step "apt-get purge hins"
in_root apt-get purge -y -qq hins >"$work/purge.log" 2>&1 || { tail -20 "$work/purge.log"; fail "purge"; }
for f in /usr/bin/hins-fw /usr/bin/hins-tlm /etc/hins/board.toml /lib/systemd/system/hins-fw.service \
         /etc/systemd/system/multi-user.target.wants/hins-fw.service /var/lib/hins; do
  [ ! -e "$root$f" ] || fail "$f left after purge"
done
echo "OK: $(basename "$deb") installs into a fresh Debian $suite root, its files and unit in place, and purges cleanly"
