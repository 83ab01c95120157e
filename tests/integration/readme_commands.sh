#!/usr/bin/env bash
# The README's commands run as written: every `build/apps/cycleshade/cycleshade ...` line of
# its ```sh blocks, from a folder laid out as a checkout is (build/ and ../shared beside it),
# so that what a new user copies works. Left out: `study-analyze`, which reads the results
# of the interactive study run before it. A line whose data or backend is missing here
# (../shared/data, Debian's occt-misc, an OpenGL 4.5 context) is a skip (exit 77), but a
# failure under CI=true (.ci/run), where all of them are there.
#   readme_commands.sh REPO_ROOT BUILD_DIR
set -uo pipefail
root="$1" build="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/main"
ln -s "$build" "$work/main/build"
[ -e "$root/../shared" ] && ln -s "$(cd "$root/../shared" && pwd)" "$work/shared"
cd "$work/main"

mapfile -t commands < <(awk '/^```sh$/ { on = 1; next } /^```$/ { on = 0 } on && /^build\/apps\/cycleshade\/cycleshade / { sub(/ +#.*$/, ""); print }' "$root/README.md")
((${#commands[@]} >= 8)) || { echo "readme_commands: only ${#commands[@]} commands found in README.md"; exit 1; }
gl=yes
ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" build/apps/cycleshade/cycleshade render --backend gl --size 8x8 -o "$work/gl.png" \
  >/dev/null 2>&1 || gl=no
missing() {  # what command $1 needs that is not here, or nothing
  if [[ "$1" == *"../shared/"* && ! -e "$work/shared/data" ]]; then echo "../shared/data"
  elif [[ "$1" == *"/usr/share/opencascade/"* && ! -d /usr/share/opencascade/data ]]; then echo "occt-misc"
  elif [[ "$1" == *"--backend gl"* && $gl == no ]]; then echo "an OpenGL 4.5 context"
  fi
}
failed=0 ran=0 skipped=0
for c in "${commands[@]}"; do
  case "$c" in *" study-analyze "*) continue ;; esac
  need="$(missing "$c")"
  if [ -n "$need" ]; then
    if [ "${CI:-}" = "true" ]; then echo "FAIL ($need missing under CI): $c"; failed=1; else echo "skip ($need): $c"; skipped=1; fi
    continue
  fi
  echo "+ $c"
  # Mesa's driver keeps allocations to exit, which a sanitizer build would report as leaks.
  if ! ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" timeout 600 bash -c "$c" >"$work/out.txt" 2>&1; then
    echo "FAIL: $c"; cat "$work/out.txt"; failed=1
  fi
  ran=$((ran + 1))
done
echo "readme_commands: $ran commands ran"
((failed)) && exit 1
((skipped)) && exit 77
exit 0
