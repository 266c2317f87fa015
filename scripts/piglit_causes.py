#!/usr/bin/env python3
# The failures of a `pipette shader-test --results` file grouped by cause: each file that did not
# pass is put under the first cause whose pattern its message matches (else under its message with
# numbers and names blanked), and the causes are printed with their counts, largest first.
# With --expectations, prints instead an expectations list (path<TAB>result<TAB>reason) of the
# files that did not pass, the reason being the cause and the runner's message.
#
#   scripts/piglit_causes.py RESULTS.tsv [--examples N] [--expectations]
import argparse
import collections
import re
import sys

# (cause, pattern on the result's message). Order matters: the first match wins.
CAUSES = [
    ("requires extension: {0}", r"requires (GL_\w+), which Pipette does not implement"),
    ("requires {0}", r"requires (GL_MAX_\w+|GLSL ES|OpenGL ES|GLSL|GL) "),
    ("unsupported section [{0}]", r"\[([a-z ]+)\]: Pipette runs GLSL vertex and fragment shaders only"),
    ("SPIR-V only test", r"runs only as SPIR-V"),
    ("uniform location of an array or struct", r"cannot get location of uniform"),
    ("undeclared built-in under #extension: {0}", r"'(\w+)' : no matching overloaded function found"),
    ("undeclared identifier: {0}", r"'(\w+)' : undeclared identifier"),
    ("interpreter refuses: {0}", r"(\w[\w /()-]*) is not implemented"),
    ("Vulkan validation", r"(?i)validation|VUID"),
    ("line continuation", r"line continuation"),
    ("redeclared built-in block", r"gl_PerVertex"),
    ("probe mismatch", r"(?i)probe .*(expected|observed)"),
    ("expected link error, linked", r"(?i)expected .*link (error|failure)"),
    ("expected compile error, compiled", r"(?i)expected .*compile(d)? (error|failure)"),
]


def normalize(message):
    text = re.sub(r"\S+\.(shader_test|vert|frag|glsl)\S*", "FILE", message)
    text = re.sub(r"'[^']*'", "'…'", text)
    return re.sub(r"\d+(\.\d+)?", "N", text)[:160]


def short_message(message):
    # "/usr/lib/.../x.shader_test:23:14: error: text" -> "line 23: text"
    m = re.match(r"\S+\.shader_test(?: \[[a-z ]+\])?:(\d+)(?::\d+)?: (?:error: )?(.*)", message)
    text = f"line {m.group(1)}: {m.group(2)}" if m else re.sub(r"^\S+\.shader_test(?: \[[a-z ]+\])?: (error: )?", "", message)
    return text[:240]


def cause_of(status, message):
    for name, pattern in CAUSES:
        m = re.search(pattern, message)
        if m:
            return name.format(*m.groups())
    return status + ": " + normalize(message)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("results")
    parser.add_argument("--examples", type=int, default=0, help="print N file paths under each cause")
    parser.add_argument("--expectations", action="store_true", help="print an expectations list instead")
    args = parser.parse_args()
    by_cause = collections.defaultdict(list)
    total = passed = 0
    with open(args.results, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            fields = line.rstrip("\n").split("\t")
            if len(fields) < 2:
                sys.exit(f"{args.results}:{number}: expected path<TAB>status<TAB>seconds<TAB>message")
            total += 1
            status, message = fields[1], fields[3] if len(fields) > 3 else ""
            if status == "pass":
                passed += 1
                continue
            cause = cause_of(status, message)
            by_cause[cause].append(fields[0])
            if args.expectations:
                named = not cause.startswith(status + ": ")
                print(f"{fields[0]}\t{status}\t" + (cause + " (" + short_message(message) + ")" if named else short_message(message)))
    if args.expectations:
        return
    print(f"{passed} of {total} pass; {total - passed} do not, by cause:")
    for cause, paths in sorted(by_cause.items(), key=lambda kv: (-len(kv[1]), kv[0])):
        print(f"{len(paths):5d}  {cause}")
        for path in paths[: args.examples]:
            print(f"         {path}")


if __name__ == "__main__":
    main()
