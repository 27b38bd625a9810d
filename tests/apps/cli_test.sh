#!/usr/bin/env bash
# End-to-end checks of the discoverage command line: outputs, determinism, exit codes.
set -uo pipefail
bin="$1"
data="$2"
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh"
map="$data/maps/two_rooms.txt"

check "run writes outputs" "$bin" run --map "$map" --range 0.4 --start "0.55,0.25" --out "$tmp/a" -q
check "metrics header" grep -qx "iteration,explored_m2,explored_fraction,optimum_m2,frontier_cells,unemployed_robots,path_length_m" "$tmp/a/metrics.csv"
check "trajectories header" grep -qx "iteration,robot,x,y,heading,mode" "$tmp/a/trajectories.csv"
check "summary status" grep -q '"status": "complete"' "$tmp/a/summary.json"
check "summary records the automatic iteration cap" grep -q '"iteration_cap": 20000' "$tmp/a/summary.json"
check "no temporary files left" bash -c "! ls -a '$tmp/a' | grep -q tmp"
check "rerun" "$bin" run --map "$map" --range 0.4 --start "0.55,0.25" --out "$tmp/b" -q
check "deterministic metrics" cmp -s "$tmp/a/metrics.csv" "$tmp/b/metrics.csv"
check "deterministic trajectories" cmp -s "$tmp/a/trajectories.csv" "$tmp/b/trajectories.csv"
check "random starts deterministic" bash -c "'$bin' run --map '$map' --robots 3 --seed 5 --range 0.4 --out '$tmp/c' -q && '$bin' run --map '$map' --robots 3 --seed 5 --range 0.4 --out '$tmp/d' -q && cmp -s '$tmp/c/trajectories.csv' '$tmp/d/trajectories.csv'"
check "repeat from summary" bash -c "'$bin' run '$tmp/a/summary.json' --out '$tmp/f' -q && cmp -s '$tmp/a/trajectories.csv' '$tmp/f/trajectories.csv'"
check "coordinated strategy completes" bash -c "'$bin' run --map '$map' --strategy coordinated --param beta=0.5 --robots 3 --seed 2 --range 0.4 --out '$tmp/g' -q && grep -q '\"status\": \"complete\"' '$tmp/g/summary.json'"
check "bundled office scenario" "$bin" run --max-iterations 20 --out "$tmp/office" -q
check "bundled office summary" grep -q '"status": "max_iterations"' "$tmp/office/summary.json"
check "a capped run says how to raise the cap" bash -c "'$bin' run --max-iterations 5 --out '$tmp/office-cap' | grep -q 'raise it with --max-iterations N'"
check "bundled e-puck scenario" "$bin" run "$data/../../data/scenarios/epuck.yaml" --max-iterations 30 --out "$tmp/epuck" -q
check "generate writes a map pair" "$bin" generate shelving --seed 4 --width 40 --height 30 --out "$tmp/gen/shelf.yaml" -q
check "generated map loads and runs" bash -c "test -f '$tmp/gen/shelf.pgm' && '$bin' run --map '$tmp/gen/shelf.yaml' --range 1 --robots 2 --out '$tmp/gen/run' -q && grep -q '\"status\": \"complete\"' '$tmp/gen/run/summary.json'"
check "generate is deterministic" bash -c "'$bin' generate comb --seed 9 --out '$tmp/gen/a.txt' -q && '$bin' generate comb --seed 9 --out '$tmp/gen/b.txt' -q && cmp -s '$tmp/gen/a.txt' '$tmp/gen/b.txt'"
check "generate unknown kind" expect_exit 2 "KIND: expected one of dashed_walls, shelving, pinholes, comb or diagonal_slits, got 'maze'" generate maze --out "$tmp/gen/x.txt"
check "generate bad extension" expect_exit 2 "out: expected a file name ending in .yaml" generate comb --out "$tmp/gen/x.png"
check "start in obstacle" expect_exit 2 "inside an obstacle" run --map "$map" --start "0.05,0.05" --out "$tmp/e"
check "start outside" expect_exit 2 "outside the map" run --map "$map" --start "50,50" --out "$tmp/e"
check "negative range" expect_exit 2 "range" run --map "$map" --range -1 --out "$tmp/e"
check "zero speed" expect_exit 2 "speed" run --map "$map" --speed 0 --out "$tmp/e"
check "zero robots" expect_exit 2 "robots" run --map "$map" --robots 0 --out "$tmp/e"
check "bad sigma" expect_exit 2 "sigma" run --map "$map" --sigma fast --out "$tmp/e"
check "unknown strategy" expect_exit 2 "strategy" run --map "$map" --strategy wander --out "$tmp/e"
check "flag errors read as the file's" expect_exit 2 "^discoverage: error: --range: robots.range: must be > 0$" run --map "$map" --range 0 --out "$tmp/e"
check "negative seed" expect_exit 2 "--seed: seed: expected a whole number from 0 to 18446744073709551615" run --map "$map" --seed -1 --out "$tmp/e"
check "seed beyond 2^64-1" expect_exit 2 "--seed: seed: expected a whole number" run --map "$map" --seed 18446744073709551616 --out "$tmp/e"
check "unknown --set key" expect_exit 2 "--set: robots.rnage: unknown key" run --map "$map" --set robots.rnage=1 --out "$tmp/e"
check "negative comm range" expect_exit 2 "^discoverage: error: --comm-range: comm.range: must be >= 0 m or inf$" run --map "$map" --comm limited --comm-range -1 --out "$tmp/e"
check "loss above 1" expect_exit 2 "^discoverage: error: --loss: comm.loss: must be a probability from 0 to 1$" run --map "$map" --loss 1.5 --out "$tmp/e"
check "negative latency" expect_exit 2 "^discoverage: error: --latency: comm.latency: must be between 0 and" run --map "$map" --latency -1 --out "$tmp/e"
check "negative bandwidth" expect_exit 2 "^discoverage: error: --bandwidth: comm.bandwidth: must be between 0 and" run --map "$map" --bandwidth -3 --out "$tmp/e"
check "negative forget-after" expect_exit 2 "^discoverage: error: --forget-after: comm.forget_after: must be between 0 and" run --map "$map" --forget-after -1 --out "$tmp/e"
check "unknown comm model" expect_exit 2 "^discoverage: error: --comm: comm.model: expected" run --map "$map" --comm radio --out "$tmp/e"
check "zero period" expect_exit 2 "^discoverage: error: --period: robots.period: must be between 1 and" run --map "$map" --period 0 --out "$tmp/e"
check "periods for the wrong team" expect_exit 2 "robots.period: 2 periods given for 3 robots" run --map "$map" --robots 3 --period "[1,2]" --out "$tmp/e"
check "bad relay flag" expect_exit 2 "^discoverage: error: --relay: comm.relay: expected true or false$" run --map "$map" --relay maybe --out "$tmp/e"
check "limited run writes communication metrics" bash -c "'$bin' run --map '$map' --range 0.4 --robots 2 --comm limited --comm-range 0.5 --line-of-sight true --relay true --latency 2 --loss 0.2 --bandwidth 10 --period '[1,2]' --random-phase true --max-iterations 40 --out '$tmp/comm' -q && head -1 '$tmp/comm/metrics.csv' | grep -q ',own_fraction_1,overlap_fraction,found_fraction_std,messages_sent,messages_lost,cells_sent,links,isolated_robots$' && grep -q '\"own_map_completed_at\"' '$tmp/comm/summary.json' && grep -q '\"latency\": 2' '$tmp/comm/summary.json'"
check "a limited run repeats from its summary" bash -c "'$bin' run '$tmp/comm/summary.json' --out '$tmp/comm2' -q && cmp -s '$tmp/comm/trajectories.csv' '$tmp/comm2/trajectories.csv' && cmp -s '$tmp/comm/metrics.csv' '$tmp/comm2/metrics.csv'"
check "empty --out" expect_exit 2 "--out: the output directory is empty" run --map "$map" --out ""
check "--set reaches any key" bash -c "'$bin' run --map '$map' --range 0.4 --start '0.55,0.25' --dynamics unicycle --set robots.unicycle.turn_rate=0.8 --set limits.max_iterations=7 --out '$tmp/set' -q && grep -q '\"turn_rate\": 0.8' '$tmp/set/summary.json' && grep -q '\"iterations\": 7' '$tmp/set/summary.json'"
check "an earlier run is not replaced" expect_exit 2 "--out: $tmp/a holds an earlier run; pass --overwrite" run --map "$map" --range 0.4 --start "0.55,0.25" --out "$tmp/a" -q
check "--overwrite replaces it" "$bin" run --map "$map" --range 0.4 --start "0.55,0.25" --max-iterations 3 --out "$tmp/a" --overwrite -q
check "the default name takes the next free one" bash -c "mkdir -p '$tmp/cwd' && cd '$tmp/cwd' && '$bin' run --map '$map' --range 0.4 --max-iterations 2 -q && '$bin' run --map '$map' --range 0.4 --max-iterations 2 -q && test -s runs/two_rooms-discoverage-seed1/summary.json && test -s runs/two_rooms-discoverage-seed1-2/summary.json"
check "unknown command" expect_exit 2 "^discoverage: error: unknown command 'frobnicate'$" frobnicate
check "option errors in words" expect_exit 2 "^discoverage: error: --iterations: expected a whole number >= 1, got '0'$" bench --iterations 0
check "option value missing" expect_exit 2 "^discoverage: error: --range: expected a value (METRES)$" run --range
check "render beyond the last iteration" expect_exit 2 "--iteration: the run has iterations 0 to" render "$tmp/a" --iteration 99999999 --out "$tmp/e"
check "report of a directory that is no batch" bash -c "mkdir -p '$tmp/empty' && ! '$bin' report '$tmp/empty' 2>'$tmp/report.err'; grep -q 'not a batch output directory' '$tmp/report.err' && test ! -e '$tmp/empty/report.md'"
check "missing map" expect_exit 2 "" run --map "$tmp/nope.yaml" --out "$tmp/e"
check "nothing written on error" test ! -e "$tmp/e"
check "help" expect_exit 0 "--strategy" run --help
check "strategies" expect_exit 0 "theta" strategies
check "run --render writes pictures" "$bin" run --map "$map" --range 0.4 --start "0.55,0.25;2.55,0.95" --render --snapshots 20 --animate --out "$tmp/r" -q
check "map.png is a PNG" bash -c "head -c 8 '$tmp/r/map.png' | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a'"
check "progress.png written" test -s "$tmp/r/progress.png"
check "snapshots written" test -s "$tmp/r/snapshots/iter_000000.png" -a -s "$tmp/r/snapshots/iter_000020.png"
check "animation is a GIF" bash -c "head -c 6 '$tmp/r/run.gif' | grep -q GIF89a"
# DISCOVERAGE_HAVE_MP4 (set by ctest) says whether this build was configured with FFmpeg.
if [ "${DISCOVERAGE_HAVE_MP4:-OFF}" = ON ]; then
  check "--animate=NAME.MP4 writes an MP4" bash -c "'$bin' run --map '$map' --range 0.4 --start '0.55,0.25' --max-iterations 30 --animate=VIDEO.MP4 --out '$tmp/mp4' -q && test \"\$(head -c 8 '$tmp/mp4/VIDEO.MP4' | tail -c 4)\" = ftyp"
else
  check "--animate=NAME.mp4 without FFmpeg is refused" expect_exit 2 "^discoverage: error: --animate: this build has no MP4 support .*write a .gif instead" run --map "$map" --animate=video.mp4 --out "$tmp/e"
fi
check "--animate=NAME.avi is refused" expect_exit 2 "expected a file name ending in .gif or .mp4" run --map "$map" --animate=run.avi --out "$tmp/e"
check "--animate=dir/NAME.gif is refused" expect_exit 2 "expected a file name ending in .gif or .mp4" run --map "$map" --animate=sub/run.gif --out "$tmp/e"
check "no temporary picture files" bash -c "! (ls -a '$tmp/r'; ls -a '$tmp/r/snapshots') | grep -q tmp"
check "render RUN_DIR" "$bin" render "$tmp/r" --out "$tmp/rr" -q
check "render redraws the same map" cmp -s "$tmp/r/map.png" "$tmp/rr/map.png"
check "render redraws the same progress" cmp -s "$tmp/r/progress.png" "$tmp/rr/progress.png"
check "render svg" bash -c "'$bin' render '$tmp/r' --format svg --out '$tmp/rs' -q && grep -q '<svg' '$tmp/rs/map.svg' && grep -q '<svg' '$tmp/rs/progress.svg'"
check "render pdf" bash -c "'$bin' render '$tmp/r' --format pdf --out '$tmp/rp' -q && head -c 4 '$tmp/rp/map.pdf' | grep -q '%PDF'"
check "render objective and star" bash -c "'$bin' render '$tmp/r' --iteration 5 --objective --star --robot 1 --out '$tmp/ro' -q && test -s '$tmp/ro/objective_iter000005_robot1.png' && test -s '$tmp/ro/star_iter000005_robot1.png'"
check "discoverage-endgame run" "$bin" run --map "$map" --strategy discoverage-endgame --range 0.4 --start "0.55,0.25;2.55,0.95" --out "$tmp/eg" -q
# The replayed decision is the run's: the heading printed after iteration K is the one recorded at K + 1.
for k in 10 20; do
  check "render --objective of discoverage-endgame after iteration $k names its rule and the run's heading" bash -c "
    line=\$('$bin' render '$tmp/eg' --iteration $k --objective --robot 1 --out '$tmp/ego' | head -1)
    echo \"\$line\" | grep -Eq '^robot 1 after iteration $k: σ = [0-9.e-]+ m, (the objective decides|it collects the remnant of its nearest frontier cell|it hands over to its nearest frontier cell), heading -?[0-9.]+ rad$' &&
    test -s '$tmp/ego/objective_iter0000${k}_robot1.png' &&
    want=\$(awk -F, '\$1 == $((k + 1)) && \$2 == 1 { printf \"%.4f\", \$5 }' '$tmp/eg/trajectories.csv') &&
    test \"\${line##*heading }\" = \"\$want rad\""
done
# A robot without frontier cells has no objective to draw: the refusal says what moved it instead.
check "discoverage-endgame team run" "$bin" run --map "$map" --strategy discoverage-endgame --range 0.4 --start "0.55,0.25;2.55,0.95;1.55,0.55" --out "$tmp/eg3" -q
# The iteration before the first recorded cover decision, and its robot.
read -r k r <<<"$(awk -F, '$6 == "cover" { print $1 - 1, $2; exit }' "$tmp/eg3/trajectories.csv")"
check "the team run has a robot without frontier cells" test -n "$r"
check "render --objective of a robot without frontier cells says what moved it" expect_exit 2 "^discoverage: error: --objective: robot $r has no frontier cells at iteration $k: it \(heads for another robot's frontier (seek_frontier)\|covers its Voronoi cell\)$" render "$tmp/eg3" --iteration "$k" --objective --robot "$r" --out "$tmp/e"
check "mindist run" "$bin" run --map "$map" --strategy mindist --range 0.4 --start "0.55,0.25" --max-iterations 5 --out "$tmp/md" -q
check "render --objective refuses a run without a heading objective" expect_exit 2 "^discoverage: error: --objective: the run's strategy 'mindist' has no heading objective; it is drawn for discoverage and discoverage-endgame runs$" render "$tmp/md" --objective --out "$tmp/e"
check "render a limited run's own map, links and heard positions" bash -c "'$bin' render '$tmp/comm' --iteration 10 --own-map 1 --links --heard --out '$tmp/rc' -q && test -s '$tmp/rc/map.png' && '$bin' render '$tmp/comm' --iteration 10 --out '$tmp/rcu' -q && ! cmp -s '$tmp/rc/map.png' '$tmp/rcu/map.png'"
check "render --links alone draws on the union" bash -c "'$bin' render '$tmp/comm' --iteration 10 --links --out '$tmp/rcl' -q && test -s '$tmp/rcl/map.png'"
for flag in "--own-map 0" --links --heard; do
  check "render $flag refused on an ideal run" expect_exit 2 "^discoverage: error: ${flag%% *}: the run used ideal communication (one map shared by the whole team): it has no own maps, links or last heard positions; run it with --comm limited$" render "$tmp/r" $flag --out "$tmp/e"
done
check "render --own-map beyond the team" expect_exit 2 "^discoverage: error: --own-map: expected 0..1$" render "$tmp/comm" --own-map 2 --out "$tmp/e"
check "render help lists the communication layers" bash -c "'$bin' render --help | grep -q -- --own-map && '$bin' render --help | grep -q -- --links && '$bin' render --help | grep -q -- --heard"
check "run --render-format svg" bash -c "'$bin' run --map '$map' --range 0.4 --start '0.55,0.25' --render --render-format svg --out '$tmp/rsv' -q && test -s '$tmp/rsv/map.svg'"
check "render not a run dir" expect_exit 2 "summary.json" render "$tmp"
check "render bad format" expect_exit 2 "format" render "$tmp/r" --format bmp
check "render help" expect_exit 0 "--objective" render --help
check "run help lists picture options" expect_exit 0 "--animate-every" run --help
check "bench names the search kernel" bash -c "'$bin' bench --map '$map' --repeat 1 | grep -Eq 'search kernel (avx512|avx2|portable)$'"
check "bench --param reaches the strategy" expect_exit 2 "^discoverage: error: --param: strategy.theta: strategy 'discoverage': parameter 'theta' = -1 is outside" bench --map "$map" --param theta=-1
check "bench --param needs a value" expect_exit 2 "^discoverage: error: --param: expected NAME=NUMBER, got 'theta'$" bench --map "$map" --param theta
check "bench --set reaches any key" bash -c "'$bin' bench --map '$map' --set robots.count=3 --set limits.max_iterations=5 --json | grep -q '\"robots\": 3' && '$bin' bench --map '$map' --set limits.max_iterations=5 --json | grep -q '\"iterations\": 5,'"
check "bench json names the search kernel" bash -c "'$bin' bench --map '$map' --repeat 1 --json | grep -Eq '\"search_kernel\": \"(avx512|avx2|portable)\"'"
check "memory limit refuses a run" expect_exit 2 "two_rooms.txt: a run on .* cells with 1 robot needs about .* (estimate), more than the memory limit 1.00 KiB; raise the limit with --memory-limit SIZE" run --map "$map" --memory-limit 1K --out "$tmp/e"
check "memory limit in words" expect_exit 2 "^discoverage: error: --memory-limit: expected a size such as 4G" run --map "$map" --memory-limit lots --out "$tmp/e"
check "a memory limit that fits" "$bin" run --map "$map" --range 0.4 --start "0.55,0.25" --memory-limit 1G --max-iterations 2 --out "$tmp/ml" -q
# A PNG header claiming 16384 x 16384 pixels (the cell limit), a wrong CRC and no pixel data: the
# budget refuses it from the header (libpng would have called it invalid).
printf '\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\x40\0\0\0\x40\0\x08\0\0\0\0\0\0\0\0' > "$tmp/bomb.png"
printf 'image: bomb.png\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' > "$tmp/bomb.yaml"
check "a huge PNG is refused before decoding" expect_exit 2 "bomb.yaml: a run on 16384 x 16384 cells with 4 robots needs about [0-9][0-9.]* GiB (estimate), more than the memory limit 1.00 GiB" run --map "$tmp/bomb.yaml" --robots 4 --memory-limit 1G --out "$tmp/e"
check "batch refuses parallel runs above the limit" bash -c "printf 'maps: [\"$map\"]\nstrategies: [discoverage]\nteam_sizes: [1, 2]\nstarts: 2\n' > '$tmp/ml_sweep.yaml' && out=\$('$bin' batch '$tmp/ml_sweep.yaml' --out '$tmp/mlb' --jobs 2 --memory-limit 1K 2>&1); test \$? -eq 2 && grep -q '2 parallel runs on .* more than the memory limit 1.00 KiB; raise the limit with --memory-limit SIZE' <<<\"\$out\""
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
