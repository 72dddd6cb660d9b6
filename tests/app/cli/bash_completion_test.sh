#!/usr/bin/env bash
# tests/app/bash_completion_test.sh: the installed completion script completes prosodb's subcommands and options.
# bash_completion_test.sh PROSODB COMPLETION_SCRIPT
set -u
program=$1
source "$2"
failures=0

# Completes the command line "$@" (the last word is the one being typed) and checks that the
# candidates include $expected.
expect() {
    local expected=$1
    shift
    COMP_WORDS=("$program" "$@")
    COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
    COMPREPLY=()
    _prosodb
    if ! printf '%s\n' "${COMPREPLY[@]}" | grep -qxF -- "$expected"; then
        echo "FAIL: prosodb $* <TAB> offers [${COMPREPLY[*]}], not $expected"
        failures=$((failures + 1))
    fi
}

# And that it offers nothing (left to file names) for an argument.
expect_none() {
    COMP_WORDS=("$program" "$@")
    COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
    COMPREPLY=()
    _prosodb
    if [ ${#COMPREPLY[@]} -ne 0 ]; then
        echo "FAIL: prosodb $* <TAB> offers [${COMPREPLY[*]}], expected file names"
        failures=$((failures + 1))
    fi
}

expect demo ""
expect rig r
expect --version --ver
expect show rig ""
expect --rig rig show --r
expect --items demo /tmp/d --it
expect_none demo ""

complete -p prosodb >/dev/null || { echo "FAIL: no completion registered for prosodb"; failures=$((failures + 1)); }
[ "$failures" -eq 0 ] && echo "bash completion: all checks passed"
exit $((failures > 0))
