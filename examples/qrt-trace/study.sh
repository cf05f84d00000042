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
#                    --plan all, halton with the seeds $PLAN_SEEDS (its RMS
#                    moves by several percent from seed to seed, more than
#                    the plans differ in some scenes). Then the cost of each
#                    plan at $COST_SPP spp: the two plans rendered in turn
#                    $COST_REPEAT times, the least CPU time of each kept
#                    (single runs vary by tens of percent on a shared
#                    machine), and the dimensions drawn per sample. Rows into
#                    $OUT/study/rows.txt and cost.txt.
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
# techniques whose --plan all runs are repeated with several seeds
SEED_TECHS=${SEED_TECHS:-halton}
PLAN_SEEDS=${PLAN_SEEDS:-1 2 3 4}
COST_SPP=${COST_SPP:-64}
COST_REPEAT=${COST_REPEAT:-5}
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

# one render (scene tech plan spp seed): prints "scene tech plan spp seed
# rms cpu_s draws_per_sample"
one() {
	log="$OUT/study/last.log"
	$TRACE "$1" --size "$SIZE" --spp "$4" --sampler "$2" --plan "$3" --seed "$5" -j 1 \
		--ref "$OUT/ref/$1.$SIZE.$REF_SPP.pfm" --stats 2> "$log" || { cat "$log" >&2; exit 1; }
	rms=$(sed -n 's/^rms: //p' "$log")
	cpu=$(sed -n 's/^time: .*: cpu \([^ ]*\) s, .*/\1/p' "$log")
	draws=$(sed -n 's/^draws: \([^ ]*\) .*/\1/p' "$log")
	echo "$1 $2 $3 $4 $5 $rms $cpu $draws"
}

in_list() {
	case " $2 " in *" $1 "*) return 0 ;; esac
	return 1
}

sweep() {
	mkdir -p "$OUT/study"
	for s in $SCENES; do
		[ -f "$OUT/ref/$s.$SIZE.$REF_SPP.pfm" ] || { echo "no reference for $s: run study.sh refs" >&2; exit 1; }
	done
	rows="$OUT/study/rows.txt"
	{
		echo "# qrt-trace study: size $SIZE, reference $REF_SPP spp (independent, seed $REF_SEED), seed $SEED"
		echo "# scene technique plan spp seed rms_measured cpu_seconds draws_per_sample"
	} > "$rows.tmp"
	for s in $SCENES; do
		for t in $TECHS; do
			for n in $(spp_list "$t"); do
				one "$s" "$t" scene "$n" "$SEED" >> "$rows.tmp"
			done
			if in_list "$t" "$PLAN_TECHS"; then
				seeds=$SEED
				in_list "$t" "$SEED_TECHS" && seeds=$PLAN_SEEDS
				for seed in $seeds; do
					for n in $(spp_list "$t"); do
						[ "$seed" = "$SEED" ] || one "$s" "$t" scene "$n" "$seed" >> "$rows.tmp"
						one "$s" "$t" all "$n" "$seed" >> "$rows.tmp"
					done
				done
			fi
			echo "  $s $t done" >&2
		done
	done
	mv "$rows.tmp" "$rows"
	echo "wrote $rows ($(grep -vc '^#' "$rows") renders)"

	cost="$OUT/study/cost.txt"
	echo "# scene technique plan spp least_cpu_seconds draws_per_sample (of $COST_REPEAT runs)" > "$cost.tmp"
	for s in $SCENES; do
		for t in $PLAN_TECHS; do
			n=$COST_SPP
			[ "$t" = optimized ] && n=64
			best_scene= best_all=
			k=0
			while [ $k -lt "$COST_REPEAT" ]; do
				for p in scene all; do
					set -- $(one "$s" "$t" $p "$n" "$SEED")
					if [ $p = scene ]; then
						best_scene=$(echo "$7 ${best_scene:-$7}" | awk '{ print ($1 < $2) ? $1 : $2 }')
						d_scene=$8
					else
						best_all=$(echo "$7 ${best_all:-$7}" | awk '{ print ($1 < $2) ? $1 : $2 }')
						d_all=$8
					fi
				done
				k=$((k + 1))
			done
			echo "$s $t scene $n $best_scene $d_scene" >> "$cost.tmp"
			echo "$s $t all $n $best_all $d_all" >> "$cost.tmp"
		done
	done
	mv "$cost.tmp" "$cost"
	echo "wrote $cost"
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
		-v seed="$SEED" -v plan_seeds="$PLAN_SEEDS" -v seed_techs="$SEED_TECHS" -v crepeat="$COST_REPEAT" \
		-f examples/qrt-trace/study.awk "$OUT/study/se.txt" "$rows" "$OUT/study/cost.txt" \
		> "$DOCS/tracer-study.md.tmp"
	mv "$DOCS/tracer-study.md.tmp" "$DOCS/tracer-study.md"
	echo "wrote $DOCS/tracer-study.md"
	# the blocks between <!-- BEGIN name --> and <!-- END name --> in
	# tracer.md are copies of the same blocks of tracer-study.md
	if [ -f "$DOCS/tracer.md" ]; then
		awk -v src="$DOCS/tracer-study.md" '
			BEGIN {
				while ((getline l < src) > 0) {
					if (l ~ /^<!-- BEGIN [a-z0-9]+ -->$/) { name = l; sub(/^<!-- BEGIN /, "", name); sub(/ -->$/, "", name); blk[name] = ""; cur = name; continue }
					if (l ~ /^<!-- END [a-z0-9]+ -->$/) { cur = ""; continue }
					if (cur != "") blk[cur] = blk[cur] l "\n"
				}
			}
			/^<!-- BEGIN [a-z0-9]+ -->$/ {
				name = $0; sub(/^<!-- BEGIN /, "", name); sub(/ -->$/, "", name)
				if (!(name in blk)) { print "tracer.md: no block " name " in " src > "/dev/stderr"; exit 1 }
				print; printf "%s", blk[name]; skip = 1; next
			}
			/^<!-- END [a-z0-9]+ -->$/ { skip = 0 }
			!skip { print }
		' "$DOCS/tracer.md" > "$DOCS/tracer.md.tmp"
		mv "$DOCS/tracer.md.tmp" "$DOCS/tracer.md"
		echo "updated the study tables in $DOCS/tracer.md"
	fi
	rm -f "$DOCS/img/tracer-plan-time.png"
	gnuplot -e "dir='$OUT/study/plot'; img='$DOCS/img'; scenes='$SCENES'; techs='$TECHS'; ptechs='$PLAN_TECHS'; stechs='$SEED_TECHS'; nseeds=$(echo $PLAN_SEEDS | wc -w)" \
		examples/qrt-trace/study.gp
	echo "wrote $DOCS/img/tracer-*.png"
}

case ${1:-} in
refs) refs ;;
sweep) sweep ;;
report) report ;;
*) echo "usage: study.sh refs|sweep|report" >&2; exit 2 ;;
esac
