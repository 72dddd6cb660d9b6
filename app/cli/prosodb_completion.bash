# app/cli/prosodb_completion.bash: bash completion of prosodb's subcommands and options, installed as
# share/bash-completion/completions/prosodb.
#
# The words are read at completion time from the program's own help (CLI11's layout: after the
# "Usage:" line, options are lines "  -x,--long ..." and subcommands are lines "  name ..." under
# "Subcommands:"), so a command or an option added to prosodb is completed without editing this file.

# Prints the options (section "options") or subcommands (section "subcommands") of the help text
# on stdin, one per line.
_prosodb_help_words() {
    awk -v section="$1" '
        /^Usage:/ { usage = 1; next }
        !usage { next }
        /^[A-Za-z][A-Za-z ]*:[[:space:]]*$/ { heading = tolower($0); sub(/:.*/, "", heading); next }
        section == "options" && /^  -/ {
            n = split($1, names, ",")
            for (i = 1; i <= n; i++) if (names[i] ~ /^-/) print names[i]
        }
        section == "subcommands" && heading == "subcommands" && /^  [^ -]/ { print $1 }
    '
}

_prosodb() {
    local cur=${COMP_WORDS[COMP_CWORD]}
    local program=${COMP_WORDS[0]}
    local -a chain=()
    local help subcommands word i
    help=$("$program" --help 2>/dev/null) || return 0
    subcommands=$(_prosodb_help_words subcommands <<<"$help")
    # Each word before the cursor that names a subcommand of the command so far descends into it.
    for ((i = 1; i < COMP_CWORD; i++)); do
        word=${COMP_WORDS[i]}
        [[ -n $subcommands && $word != -* ]] || continue
        if grep -qxF -- "$word" <<<"$subcommands"; then
            chain+=("$word")
            help=$("$program" "${chain[@]}" --help 2>/dev/null) || return 0
            subcommands=$(_prosodb_help_words subcommands <<<"$help")
        fi
    done
    local words
    if [[ $cur == -* ]]; then
        words=$(_prosodb_help_words options <<<"$help")
    else
        words=$subcommands
    fi
    # No subcommand to offer: the word is an argument, left to readline's file names (-o default).
    [[ -n $words ]] || return 0
    local IFS=$'\n'
    COMPREPLY=($(compgen -W "$words" -- "$cur"))
}

complete -o default -F _prosodb prosodb
