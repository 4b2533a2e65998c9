#!/usr/bin/env bash
# After changing generation, a preset or the renderer on purpose: refreshes the golden skeleton hashes
# (tests/core/preset_test.cpp), the preset size table (docs/seed-format.md), the reference render
# (tests/data/render/) and the binary species seeds of the fuzzer (tests/fuzz/corpus/species_binary/).
# Look at the renders and read the diff before committing.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build --preset release -j"$(nproc)" --target seedwood seedwood_core_tests seedwood_editor_tests >/dev/null
python3 - <<'PY'
import json, os, re, subprocess
out = subprocess.run(["build/release/tests/seedwood_core_tests", "--gtest_filter=Presets.GoldenSkeletonHashes"],
                     capture_output=True, text=True).stdout
found = dict(re.findall(r"^([a-z0-9_]+): actual 0x([0-9a-f]+)$", out, re.M))
if found:
    p = "tests/core/preset_test.cpp"
    s = open(p).read()
    block = re.search(r"kGolden = \{\n(.*?)\};", s, re.S)
    golden = dict(re.findall(r'\{"([a-z0-9_]+)", 0x([0-9a-f]+)ull\}', block.group(1)))
    golden.update(found)
    rows = "".join('    {"%s", 0x%sull},\n' % kv for kv in sorted(golden.items()))
    s = s[:block.start(1)] + rows + s[block.end(1):]
    open(p, "w").write(s)
table = []
for n in sorted(os.listdir("presets/species")):
    p = "presets/species/" + n
    info = json.loads(subprocess.run(["build/release/editor/seedwood", "info", p, "--json"], capture_output=True, text=True).stdout)
    table.append("| %s | %d | %d |" % (n[:-5], os.path.getsize(p), info["species"][0]["binaryBytes"]))
p = "docs/seed-format.md"
s = open(p).read()
s = re.sub(r"(\| --- \| --- \| --- \|\n).*?(<!-- end of sizes -->)", lambda m: m.group(1) + "\n".join(table) + "\n" + m.group(2), s, flags=re.S)
open(p, "w").write(s)
PY
cmake --build --preset release -j"$(nproc)" --target seedwood seedwood_core_tests seedwood_editor_tests >/dev/null
SEEDWOOD_UPDATE_REFERENCES=1 build/release/tests/seedwood_editor_tests --gtest_filter='Render.*Reference*' >/dev/null
SEEDWOOD_UPDATE_REFERENCES=1 build/release/tests/seedwood_core_tests \
  --gtest_filter='SpeciesBinary.TheFuzzCorpusHoldsTheShippedSpeciesBinaryForms' >/dev/null
git diff --stat
