#!/usr/bin/env bash
# The documentation (README.md, docs/*.md) stays true: every relative link resolves, and every
# command in it runs as written.
#
#   tests/docs_check.sh links    SOURCE
#   tests/docs_check.sh commands SOURCE REPOSE WORK
#
# The convention (docs/development.md, "Documentation"): a ```sh block holds commands, run from
# the repository root one block after another (README.md first, then docs/*.md in name order),
# with `repose` on the PATH and ./build/study/repose both the tested binary. Each block runs in
# `bash -euo pipefail`; it fails the test when it exits non-zero. A ```text block is a synopsis
# or output and is not run; a fence must name its language, so that no command hides in a bare
# one. The line just above a ```sh fence may say:
#   <!-- docs: not run (REASON) -->  the block is too long or needs root (the quick start, the
#                                    test suite, a cluster): it is only checked by `bash -n`,
#                                    and the repository files it names must exist;
#   <!-- docs: dry run -->           its `repose run` and `repose calibrate` lines run with
#                                    --dry-run (which loads and checks every file and prints the
#                                    plan and its cost); its other lines are not run.
# The commands run in WORK/root, whose entries are links to the repository's (results/ and
# build/ are its own), so what they write stays in WORK.
set -euo pipefail

mode=${1:?usage: docs_check.sh links|commands SOURCE [REPOSE WORK]}
source_dir=$(cd "${2:?SOURCE}" && pwd)
cd "$source_dir"
pages=(README.md)
for page in docs/*.md; do pages+=("$page"); done

# The fenced blocks of a page as "start_line<TAB>language<TAB>marker" records, the marker being
# the comment just above the fence (or empty); fails on a fence without a language.
fences() {
  awk -v page="$1" '
    /^[ ]*```/ {
      if (!inside) {
        lang = $0; sub(/^[ ]*```/, "", lang); gsub(/[ \t]/, "", lang)
        if (lang == "") { printf "%s:%d: a fence must name its language (sh, text, toml, ...)\n", page, NR > "/dev/stderr"; bad = 1 }
        marker = previous; sub(/^[ ]*/, "", marker)
        if (marker !~ /^<!-- docs: /) marker = ""
        printf "%d\t%s\t%s\n", NR, lang, marker
        inside = 1
      } else inside = 0
      previous = $0; next
    }
    { previous = $0 }
    END { exit bad }' "$1"
}

# The body of the block whose fence opens at line $2 of page $1.
block_body() {
  awk -v start="$2" 'NR > start { if ($0 ~ /^[ ]*```/) exit; print }' "$1"
}

# The GitHub anchors of a page's headings (outside fences).
anchors() {
  awk '/^[ ]*```/ { inside = !inside; next } !inside && /^#+ / { sub(/^#+ /, ""); print }' "$1" |
    sed -E 's/`//g; s/[A-Z]/\L&/g; s/[^a-z0-9 _-]//g; s/ /-/g'
}

check_links() {
  local failures=0 page link target anchor dir
  for page in "${pages[@]}"; do
    fences "$page" > /dev/null || failures=$((failures + 1))
    dir=$(dirname "$page")
    # Links outside fences and inline code: ](target).
    while IFS= read -r link; do
      case "$link" in http://* | https://* | mailto:*) continue ;; esac
      target=${link%%#*}
      anchor=""
      [[ "$link" == *"#"* ]] && anchor=${link#*#}
      local resolved="$page"
      if [[ -n "$target" ]]; then
        resolved="$dir/$target"
        if [[ ! -e "$resolved" ]]; then
          echo "$page: link ($link): $resolved does not exist" >&2
          failures=$((failures + 1))
          continue
        fi
      fi
      if [[ -n "$anchor" ]]; then
        if [[ "$resolved" != *.md ]] || ! anchors "$resolved" | grep -qxF -- "$anchor"; then
          echo "$page: link ($link): no heading with anchor #$anchor in $resolved" >&2
          failures=$((failures + 1))
        fi
      fi
    done < <(awk '/^[ ]*```/ { inside = !inside; next } !inside' "$page" | sed -E 's/`[^`]*`//g' |
      grep -oE '\]\([^) ]+\)' | sed -E 's/^\]\(//; s/\)$//')
  done
  if ((failures > 0)); then
    echo "docs: $failures broken link(s) or fence(s)" >&2
    exit 1
  fi
  echo "docs: every relative link in ${pages[*]} resolves"
}

# Repository files a block names (designs/..., tests/..., scripts/..., docs/..., bench/...).
check_named_files() {
  local page=$1 line=$2 body=$3 path failures=0
  for path in $(grep -oE '(^|[ =(])(designs|tests|scripts|docs|bench|fuzz|engine|study)/[A-Za-z0-9_./-]*[A-Za-z0-9_]' <<< "$body" |
    sed -E 's/^[ =(]//' | sort -u); do
    if [[ ! -e "$source_dir/$path" ]]; then
      echo "$page:$line: the block names $path, which does not exist" >&2
      failures=1
    fi
  done
  return $failures
}

check_commands() {
  local repose=${1:?REPOSE} work=${2:?WORK}
  repose=$(cd "$(dirname "$repose")" && pwd)/$(basename "$repose")
  rm -rf "$work"
  mkdir -p "$work/bin" "$work/root/results" "$work/root/build/study" "$work/blocks"
  ln -s "$repose" "$work/bin/repose"
  ln -s "$repose" "$work/root/build/study/repose"
  local entry
  for entry in "$source_dir"/* "$source_dir"/.[!.]*; do
    case "$(basename "$entry")" in build* | results | .git) continue ;; esac
    [[ -e "$entry" ]] && ln -s "$entry" "$work/root/$(basename "$entry")"
  done
  local page start lang marker body failures=0 ran=0 skipped=0 n=0 t0
  for page in "${pages[@]}"; do
    while IFS=$'\t' read -r start lang marker; do
      [[ "$lang" == sh ]] || continue
      n=$((n + 1))
      body=$(block_body "$page" "$start")
      local script="$work/blocks/$n.sh"
      printf '%s\n' "$body" > "$script"
      if ! bash -n "$script" 2> "$work/blocks/$n.err"; then
        echo "$page:$start: not valid bash: $(cat "$work/blocks/$n.err")" >&2
        failures=$((failures + 1))
        continue
      fi
      check_named_files "$page" "$start" "$body" || failures=$((failures + 1))
      case "$marker" in
        "<!-- docs: not run"*)
          skipped=$((skipped + 1))
          reason=${marker#<!-- docs: not run }; echo "-- $page:$start: not run ${reason% -->}"
          continue
          ;;
        "<!-- docs: dry run -->")
          grep -E '^(\./build/study/)?repose (run|calibrate) ' "$script" |
            sed -E 's/[[:space:]]+#.*$//; s/$/ --dry-run/' > "$script.dry" || true
          mv "$script.dry" "$script"
          ;;
        "") ;;
        *)
          echo "$page:$start: unknown marker '$marker' (docs: not run (REASON) | docs: dry run)" >&2
          failures=$((failures + 1))
          continue
          ;;
      esac
      t0=$SECONDS
      if (cd "$work/root" && PATH="$work/bin:$PATH" bash -euo pipefail "$script") \
        > "$work/blocks/$n.out" 2>&1; then
        ran=$((ran + 1))
        echo "-- $page:$start: ran in $((SECONDS - t0)) s${marker:+ (dry run)}"
      else
        echo "$page:$start: the block failed (exit $?) after $((SECONDS - t0)) s:" >&2
        sed 's/^/    /' "$script" >&2
        echo "  its output (last 20 lines):" >&2
        tail -n 20 "$work/blocks/$n.out" | sed 's/^/    /' >&2
        failures=$((failures + 1))
      fi
    done < <(fences "$page")
  done
  if ((failures > 0)); then
    echo "docs: $failures block(s) failed; $ran ran, $skipped not run" >&2
    exit 1
  fi
  echo "docs: $ran command block(s) ran as written, $skipped marked not run"
}

case "$mode" in
  links) check_links ;;
  commands) check_commands "${3:-}" "${4:-}" ;;
  *)
    echo "usage: docs_check.sh links|commands SOURCE [REPOSE WORK]" >&2
    exit 2
    ;;
esac
