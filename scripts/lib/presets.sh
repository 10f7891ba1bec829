# Sourced by the scripts that configure a CMake preset (scripts/test, run-groove, fuzz).
# Usage: source scripts/lib/presets.sh; reset_if_stale PRESET   (from the repository root)

# A build directory cached with another compiler or generator than its preset names (the debug preset moved from
# g++ to clang, every preset from Makefiles to Ninja): CMake would refuse the generator, or delete the cache and
# configure again *without* the preset's variables, so the sanitizer build would silently become a plain one. Such a
# directory starts afresh.
reset_if_stale() {
  local preset=$1 cache="build/$1/CMakeCache.txt"
  [[ -f $cache ]] || return 0
  local want_cxx want_gen have_cxx have_gen
  read -r want_gen want_cxx < <(python3 -c 'import json,sys
p={q["name"]: q for q in json.load(open("CMakePresets.json"))["configurePresets"]}
def get(name, key):
    q = p[name]
    while True:
        if key(q) is not None: return key(q)
        if "inherits" not in q: return ""
        q = p[q["inherits"]]
n = sys.argv[1]
print(get(n, lambda q: q.get("generator")) or "-", get(n, lambda q: q.get("cacheVariables", {}).get("CMAKE_CXX_COMPILER")) or "-")' "$preset")
  have_cxx=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$cache")
  have_gen=$(sed -n 's/^CMAKE_GENERATOR:[A-Z]*=//p' "$cache")
  if [[ $want_cxx != - && $(basename "$have_cxx") != "$(basename "$want_cxx")" ]]; then
    echo "==> [$preset] build/$preset was configured with $have_cxx, the preset names $want_cxx: removing it"
    rm -rf "build/$preset"
  elif [[ $want_gen != - && $have_gen != "$want_gen" ]]; then
    echo "==> [$preset] build/$preset was generated for '$have_gen', the preset names '$want_gen': removing it"
    rm -rf "build/$preset"
  fi
}
