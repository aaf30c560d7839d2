# tables.awk: m0-bench.csv -> m0-bench.md (awk -F, -v calib=calibration,EXPECTED,MEASURED -f tables.awk CSV).
# Table 1: the standard rows, both CPUs, full frame and bands (instructions in millions, the band/full
# ratio, fps at 133 MHz = 133e6 / instructions: an upper bound, instructions are not cycles), RAM
# (stack included) and the stack high-water mark (the largest of the full frame's and the bands' rows).
# Table 2: the trade rows (full frame): combined and rows_combined k = 1..6 and adaptive budgets against
# phong and gouraud.
function label(mode, k, budget) {
    if (mode == "combined" || mode == "rows_combined") return mode " k=" k
    if (mode == "adaptive") return "adaptive " budget " LSB"
    return mode
}
function mi(n) { return sprintf("%.2f", n / 1e6) }
function fps(n) { return sprintf("%.2f", 133e6 / n) }
function ratio(a, b) { return b > 0 ? sprintf("%.2fx", a / b) : "-" }
function is_standard(l) {
    return l == "flat" || l == "gouraud" || l == "phong" || l == "combined k=3" || l == "adaptive 1 LSB" ||
           l == "adaptive 4 LSB" || l == "rows_combined k=3"
}
function add(list, n, v,    i) {
    for (i = 1; i <= n; ++i) if (list[i] == v) return n
    list[n + 1] = v
    return n + 1
}
NR > 1 {
    l = label($3, $4, $5)
    key = $1 SUBSEP $2 SUBSEP l SUBSEP $6
    ins[key] = $7; ram[key] = $10; code[$1 SUBSEP $3] = $9; px[$2] = $8
    sk = $1 SUBSEP $2 SUBSEP l
    if ($11 + 0 > stack[sk] + 0) stack[sk] = $11
    ncpu = add(cpus, ncpu, $1); nscene = add(scenes, nscene, $2); nlabel = add(labels, nlabel, l)
}
END {
    split(calib, c, ",")
    printf "Calibration (cortex-m0 program, a loop of 2 instructions a turn): %d instructions expected, %d measured (%+.4f %%).\n\n", c[2], c[3], (c[3] - c[2]) * 100 / c[2]
    printf "Instructions per 240x240 RGB565 + 16-bit depth frame, in millions; fps at 133 MHz = 133e6 / instructions\n"
    printf "(an upper bound: instructions, not cycles); bands as a multiple of the full frame; RAM in bytes,\n"
    printf "the stack high-water mark included; stack: the largest high-water mark of the full frame and the bands.\n\n"
    printf "| cpu | scene | mode | full frame | fps 133 MHz | 16-line bands | 8-line bands | code bytes | RAM full | RAM 16 | RAM 8 | stack |\n"
    printf "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n"
    for (ci = 1; ci <= ncpu; ++ci) for (si = 1; si <= nscene; ++si) for (li = 1; li <= nlabel; ++li) {
        l = labels[li]
        if (!is_standard(l)) continue
        base = cpus[ci] SUBSEP scenes[si] SUBSEP l
        if (!((base SUBSEP 0) in ins)) continue
        f = ins[base SUBSEP 0]; b16 = ins[base SUBSEP 16]; b8 = ins[base SUBSEP 8]
        split(l, w, " ")
        printf "| %s | %s | %s | %s | %s | %s (%s) | %s (%s) | %d | %d | %d | %d | %d |\n", cpus[ci], scenes[si], l, mi(f), fps(f),
            mi(b16), ratio(b16, f), mi(b8), ratio(b8, f), code[cpus[ci] SUBSEP w[1]], ram[base SUBSEP 0],
            ram[base SUBSEP 16], ram[base SUBSEP 8], stack[base]
    }
    printf "\nThe trade (full frame, millions of instructions; in brackets: against phong):\n\n"
    printf "| cpu | mode |"
    for (si = 1; si <= nscene; ++si) printf " %s |", scenes[si]
    printf "\n|---|---|"
    for (si = 1; si <= nscene; ++si) printf "---:|"
    printf "\n"
    for (ci = 1; ci <= ncpu; ++ci) for (li = 1; li <= nlabel; ++li) {
        l = labels[li]
        if (l ~ /^flat/) continue
        printf "| %s | %s |", cpus[ci], l
        for (si = 1; si <= nscene; ++si) {
            k = cpus[ci] SUBSEP scenes[si] SUBSEP l SUBSEP 0
            p = ins[cpus[ci] SUBSEP scenes[si] SUBSEP "phong" SUBSEP 0]
            printf " %s |", (k in ins) ? mi(ins[k]) " (" ratio(ins[k], p) ")" : "-"
        }
        printf "\n"
    }
    printf "\nPixels covered:"
    for (si = 1; si <= nscene; ++si) printf " %s %d%s", scenes[si], px[scenes[si]], si < nscene ? "," : ".\n"
}
