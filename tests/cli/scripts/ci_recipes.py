#!/usr/bin/env python3
"""Checks docs/verification.md's CI recipes: every ```yaml block parses (PyYAML), and the
GitHub Actions, GitLab, Kubernetes and Slurm recipes each shard `crazysim check` and end in
`crazysim merge` (python3-yaml, in .ci/setup). Usage: ci_recipes.py FILE.md"""
import re
import sys

import yaml


def main(path):
    text = open(path).read()
    section = text[text.index("## CI recipes"):]
    section = section[:section.index("\n## ", 1)]
    yaml_blocks = re.findall(r"```yaml\n(.*?)```", section, re.S)
    sh_blocks = re.findall(r"```sh\n(.*?)```", section, re.S)
    docs = [yaml.safe_load(b) for b in yaml_blocks]  # raises on a malformed recipe
    if len(docs) != 3 or len(sh_blocks) != 2:
        print(f"expected 3 yaml (GitHub, GitLab, Kubernetes) and 2 sh (Slurm) blocks, got "
              f"{len(docs)} and {len(sh_blocks)}")
        return 1
    github, gitlab, k8s = docs
    steps = [s.get("run", "") for s in github["jobs"]["check"]["steps"]]
    merge_steps = [s.get("run", "") for s in github["jobs"]["merge"]["steps"]]
    checks = {
        "GitHub": any("--shard ${{ matrix.shard }}/4" in s for s in steps)
        and any(s.startswith("crazysim merge") for s in merge_steps)
        and github["jobs"]["merge"]["needs"] == "check",
        "GitLab": gitlab["check"]["parallel"] == 4
        and gitlab["merge"]["script"].startswith("crazysim merge")
        and gitlab["merge"]["needs"] == ["check"],
        "Kubernetes": k8s["spec"]["completionMode"] == "Indexed"
        and "--shard auto/4" in " ".join(k8s["spec"]["template"]["spec"]["containers"][0]["command"])
        and "crazysim merge" in section.split("kind: Job")[1],
        "Slurm": "--shard auto" in sh_blocks[0] and "crazysim merge" in sh_blocks[1],
    }
    bad = [k for k, ok in checks.items() if not ok]
    if bad:
        print("recipes that do not shard and merge: " + ", ".join(bad))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
