# Sourced by the bench scripts: Clod as built for this CPU. -march=native is opt-in
# (-DCLOD_NATIVE=ON, which a plain build leaves off) and a benchmark opts in.
#   CLOD=$(native_clod SCRIPT_NAME)   # builds ROOT/build-native/clod, prints its path
native_clod() {
  local who=$1 dir="$ROOT/build-native"
  echo "$who: building Clod with -march=native (-DCLOD_NATIVE=ON) in $dir" >&2
  mkdir -p "$dir"
  if cmake -S "$ROOT" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCLOD_NATIVE=ON \
       -DCLOD_TESTS=OFF > "$dir/build.log" 2>&1 && cmake --build "$dir" --target clod >> "$dir/build.log" 2>&1; then
    echo "$dir/clod"
  else
    echo "$who: the native build failed; see $dir/build.log" >&2
  fi
}
