#!/bin/sh
# SPDX-License-Identifier: MIT
# The tracer study (make tracer-refs, make tracer-study; docs/tracer.md).
#
#   study.sh refs    each built-in scene at $SIZE with independent sampling
#                    at $REF_SPP, into $OUT/ref/SCENE.pfm, its RMS standard
#                    error into $OUT/ref/SCENE.se
#   study.sh sweep   every technique and scene at spp = 1, 2, 4, ... $MAX_SPP
#                    (the counts each technique accepts), RMS error against
#                    the reference and CPU time per pixel, with the scene's
#                    own plan; halton and the padded techniques also with
#                    --plan all. Rows into $OUT/study/rows.txt.
#   study.sh report  tables (docs/tracer-study.md) and plots (docs/img/) from
#                    the rows.
#
# The RMS error against a reference with its own noise is biased up: the
# measured mean square is E[(x - ref)^2] = MSE(x) + se_ref^2, since the
# reference's errors are independent of the estimate's. The report subtracts
# se_ref^2 (known from the reference's per-pixel sample variances) and leaves
# out of the slope fits the points where se_ref^2 is more than 2/3 of the
# measured mean square (there the difference is no longer well determined).
set -eu

TRACE=${TRACE:-./build/qrt-trace}
OUT=${OUT:-build/tracer}
SIZE=${SIZE:-64x64}
REF_SPP=${REF_SPP:-65536}
REF_JOBS=${REF_JOBS:-2}
REF_SEED=${REF_SEED:-20260101}
MAX_SPP=${MAX_SPP:-1024}
SCENES=${SCENES:-aa soft dof motion glossy all}
TECHS=${TECHS:-independent stratified halton sobol pmj02 cmj qs-hilbert qs-morton qs-gray qs-xor optimized}
# --plan all against the scene's plan: halton (later effects move to higher
# bases) and the padded techniques (they should only cost time)
PLAN_TECHS=${PLAN_TECHS:-halton independent stratified sobol pmj02 cmj optimized}
DOCS=${DOCS:-docs}
SEED=${SEED:-1}

# the sample counts a technique accepts, up to MAX_SPP
spp_list() {
	n=1
	while [ "$n" -le "$MAX_SPP" ]; do
		case $1 in
		qs-*) case $n in 1 | 4 | 16 | 64 | 256 | 1024 | 4096 | 16384 | 65536) echo $n ;; esac ;;
		optimized) case $n in 4 | 8 | 16 | 64 | 256) echo $n ;; esac ;;
		*) echo $n ;;
		esac
		n=$((n * 2))
	done
}

refs() {
	mkdir -p "$OUT/ref"
	for s in $SCENES; do
		tag="$OUT/ref/$s.$SIZE.$REF_SPP"
		if [ -f "$tag.pfm" ] && [ -f "$tag.se" ]; then
			echo "reference $s: $tag.pfm (se $(cat "$tag.se"), kept)"
			continue
		fi
		$TRACE "$s" --size "$SIZE" --spp "$REF_SPP" --sampler independent --seed "$REF_SEED" \
			-j "$REF_JOBS" --stats -o "$tag.pfm.tmp.pfm" 2> "$tag.log" ||
			{ cat "$tag.log" >&2; exit 1; }
		sed -n 's/^se: \([^ ]*\) .*/\1/p' "$tag.log" > "$tag.se"
		mv "$tag.pfm.tmp.pfm" "$tag.pfm"
		echo "reference $s: $tag.pfm, $SIZE at $REF_SPP spp: RMS standard error $(cat "$tag.se")," \
			"$(sed -n 's/^time: .*: cpu \([^ ]*\) s, wall \([^ ]*\) s.*/cpu \1 s, wall \2 s/p' "$tag.log")"
	done
}

# one render: prints "scene tech plan spp rms cpu_s"
one() {
	log="$OUT/study/last.log"
	$TRACE "$1" --size "$SIZE" --spp "$4" --sampler "$2" --plan "$3" --seed "$SEED" -j 1 \
		--ref "$OUT/ref/$1.$SIZE.$REF_SPP.pfm" --stats 2> "$log" || { cat "$log" >&2; exit 1; }
	rms=$(sed -n 's/^rms: //p' "$log")
	cpu=$(sed -n 's/^time: .*: cpu \([^ ]*\) s, .*/\1/p' "$log")
	echo "$1 $2 $3 $4 $rms $cpu"
}

sweep() {
	mkdir -p "$OUT/study"
	for s in $SCENES; do
		[ -f "$OUT/ref/$s.$SIZE.$REF_SPP.pfm" ] || { echo "no reference for $s: run study.sh refs" >&2; exit 1; }
	done
	rows="$OUT/study/rows.txt"
	{
		echo "# qrt-trace study: size $SIZE, reference $REF_SPP spp (independent, seed $REF_SEED), seed $SEED"
		echo "# scene technique plan spp rms_measured cpu_seconds"
	} > "$rows.tmp"
	for s in $SCENES; do
		for t in $TECHS; do
			for n in $(spp_list "$t"); do
				one "$s" "$t" scene "$n" >> "$rows.tmp"
			done
			case " $PLAN_TECHS " in
			*" $t "*)
				for n in $(spp_list "$t"); do
					one "$s" "$t" all "$n" >> "$rows.tmp"
				done ;;
			esac
			echo "  $s $t done" >&2
		done
	done
	mv "$rows.tmp" "$rows"
	echo "wrote $rows ($(grep -vc '^#' "$rows") renders)"
}

report() {
	rows="$OUT/study/rows.txt"
	[ -f "$rows" ] || { echo "no $rows: run study.sh sweep" >&2; exit 1; }
	mkdir -p "$OUT/study/plot" "$DOCS/img"
	px=$(echo "$SIZE" | awk -Fx '{ print $1 * $2 }')
	# se of each reference, one "scene se" line each
	for s in $SCENES; do
		echo "$s $(cat "$OUT/ref/$s.$SIZE.$REF_SPP.se")"
	done > "$OUT/study/se.txt"
	awk -v px="$px" -v plotdir="$OUT/study/plot" -v size="$SIZE" -v refspp="$REF_SPP" \
		-v maxspp="$MAX_SPP" -v cmd="${STUDY_CMD:-make tracer-study}" \
		-f examples/qrt-trace/study.awk "$OUT/study/se.txt" "$rows" > "$DOCS/tracer-study.md.tmp"
	mv "$DOCS/tracer-study.md.tmp" "$DOCS/tracer-study.md"
	echo "wrote $DOCS/tracer-study.md"
	gnuplot -e "dir='$OUT/study/plot'; img='$DOCS/img'; scenes='$SCENES'; techs='$TECHS'; ptechs='$PLAN_TECHS'" \
		examples/qrt-trace/study.gp
	echo "wrote $DOCS/img/tracer-*.png"
}

case ${1:-} in
refs) refs ;;
sweep) sweep ;;
report) report ;;
*) echo "usage: study.sh refs|sweep|report" >&2; exit 2 ;;
esac
