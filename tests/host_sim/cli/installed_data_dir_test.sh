#!/usr/bin/env bash
# hins-sim finds its scenarios beside the installed executable (<prefix>/share/hins/scenarios),
# and $HINS_SCENARIO_DIR overrides it (issue 23: the source path was baked into the binary).
# Usage: installed_data_dir_test.sh <build dir> <work dir>
# Installs with DESTDIR into the work dir only (the package's absolute paths land there too).
set -euo pipefail
build=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
DESTDIR="$work/root" cmake --install "$build" --prefix /opt/hins >/dev/null
prefix="$work/root/opt/hins"
sim="$prefix/bin/hins-sim"
[ -x "$sim" ] || { echo "FAIL: $sim was not installed"; exit 1; }
[ -f "$prefix/share/hins/scenarios/seed.toml" ] || { echo "FAIL: the scenarios were not installed"; exit 1; }
[ -f "$prefix/share/hins/turntable-programs/seed-simple.toml" ] || { echo "FAIL: the turntable programs were not installed"; exit 1; }

# A scenario only the installed folder has: the installed binary must list it.
sed 's/^name = .*/name = "only-installed"/' "$prefix/share/hins/scenarios/seed-ideal.toml" \
  > "$prefix/share/hins/scenarios/only-installed.toml"
listed=$(env -u HINS_SCENARIO_DIR "$sim" scenarios)
grep -q "^only-installed"$'\t' <<<"$listed" || { echo "FAIL: the installed hins-sim did not read share/hins/scenarios:"; echo "$listed"; exit 1; }
grep -q "^seed"$'\t' <<<"$listed" || { echo "FAIL: seed missing from the installed list"; exit 1; }

# The variable wins over both.
mkdir -p "$work/mine"
cp "$prefix/share/hins/scenarios/seed-ideal.toml" "$work/mine/mine.toml"
listed=$(HINS_SCENARIO_DIR="$work/mine" "$sim" scenarios)
[ "$(cut -f1 <<<"$listed")" = "mine" ] || { echo "FAIL: HINS_SCENARIO_DIR was not used:"; echo "$listed"; exit 1; }

# The programs too.
progs=$(env -u HINS_PROGRAM_DIR "$sim" calibrate --programs)
grep -q "^seed-simple" <<<"$progs" || { echo "FAIL: the installed hins-sim found no turntable programs"; exit 1; }
echo "installed hins-sim: scenarios and programs from $prefix/share/hins, HINS_SCENARIO_DIR overrides"
rm -rf "$work"
