#!/usr/bin/env bash
# The no-heap rule is enforced by the link: an image that calls malloc, or uses operator new,
# must fail to link with the platform's linker script and runtime (platform/cortex-m7), and
# the same image without them must link. Each case is a one-function image linked exactly as
# hins_m7_image() links (the flags of toolchain/cortex-m7.cmake, the mps2-an500 script, the
# platform's common and board archives from the nested build).
# Usage: check_heap_link_fails.sh M7_BUILD_DIR SOURCE_DIR WORK_DIR
set -uo pipefail
m7=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
flags=(-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard -Os -fno-exceptions -fno-rtti -std=c++20
       -nostartfiles --specs=nano.specs -Wl,--gc-sections -T "$src/platform/cortex-m7/mps2-an500/mps2_an500.ld")
libs=(-Wl,--whole-archive "$m7/platform/cortex-m7/mps2-an500/libhins_m7_mps2.a" "$m7/platform/cortex-m7/libhins_m7_common.a"
      -Wl,--no-whole-archive)
link() {  # NAME BODY: links an image whose hins_main has BODY; prints the linker's messages
  printf '#include <cstdlib>\nextern "C" int hins_main() { %s }\n' "$2" > "$work/$1.cpp"
  arm-none-eabi-g++ "${flags[@]}" "$work/$1.cpp" "${libs[@]}" -o "$work/$1.elf" >"$work/$1.log" 2>&1
}
fail=0
if ! link plain 'for (;;) {}'; then
  echo "FAIL: an image without any allocation does not link:"; cat "$work/plain.log"; fail=1
else
  echo "ok: an image without allocation links"
fi
for case in "malloc:void* volatile p = std::malloc(16); (void)p; for (;;) {}" \
            "new:int* volatile p = new int(1); (void)p; for (;;) {}"; do
  name=${case%%:*} body=${case#*:}
  if link "$name" "$body"; then
    echo "FAIL: an image using $name linked"; fail=1
  elif grep -q "hins: \|undefined reference to \`_sbrk'" "$work/$name.log"; then
    echo "ok: an image using $name does not link: $(grep -o "hins: [^;]*\|undefined reference to \`_sbrk'" "$work/$name.log" | head -1)"
  else
    echo "FAIL: an image using $name failed to link for another reason:"; cat "$work/$name.log"; fail=1
  fi
done
exit $fail
