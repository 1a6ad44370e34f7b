#!/bin/sh
# Gather the rows (build/stability/NAME.row) into a markdown table.
#   stability_table.sh ROWFILE...
printf '| case | extreme | exit | converged | steps | iterations | res rho / shape / V | N drift | rho min..max | quality | wall s | V | E | why not |\n'
printf '|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n'
for f in "$@"; do
    IFS='|' read -r name what rc sum < "$f"
    get() { printf '%s\n' "$sum" | tr ' ' '\n' | sed -n "s/^$1=//p" | head -n 1; }
    reason=$(printf '%s\n' "$sum" | sed -n 's/.* reason=//p')
    printf '| %s | %s | %s | %s | %s | %s | %s / %s / %s | %s | %s..%s | %s | %s | %s | %s | %s |\n' \
        "$name" "$what" "$rc" "$(get converged)" "$(get steps)" "$(get iterations)" \
        "$(get res_rho)" "$(get res_shape)" "$(get res_V)" "$(get N_drift)" \
        "$(get rho_min)" "$(get rho_max)" "$(get quality)" "$(get wall)" "$(get V)" \
        "$(get E)" "$reason"
done
