# Nightly benchmark of DryCell (bench/README.md).
#
# Runs `make bench` in a Debian bookworm container, the distribution DryCell is
# developed on, so Google Benchmark, Eigen and the compiler are the versions the
# baseline was taken with. Hosted runners are shared VMs: treat one night's
# numbers as indicative, the history as the signal.
#
# History: every run adds reports/out/bench/history/<UTC>.json. It is kept
#  - in the Actions cache (restored each night from the newest bench-history-*
#    entry, saved under a new key each run; a cache unused for 7 days is
#    evicted, a nightly job keeps it alive), so the history plot spans runs;
#  - in the run's artifact (90 days), so any night's data and the whole history
#    up to it can be downloaded, and the cache rebuilt from it if it is lost.
# We do not commit the history to a branch: that needs write permission for the
# job, adds a commit a night, and the JSON is small data, not source.
#
# The gate: BASELINE=auto compares with the newest earlier run on the same CPU
# model and core count (hosted runners change hardware between nights; ratios
# across CPU models say nothing about the code). The job fails if a benchmark is
# more than THRESHOLD slower; the report and history are uploaded either way.
name: nightly-bench

on:
  schedule:
    - cron: "23 2 * * *"   # 02:23 UTC every night
  workflow_dispatch:
    inputs:
      threshold:
        description: "fail if a benchmark is slower than the baseline by more than this fraction"
        default: "0.25"
      filter:
        description: "--benchmark_filter regex (empty: every benchmark)"
        default: ""

permissions:
  contents: read

concurrency:
  group: nightly-bench
  cancel-in-progress: false

jobs:
  bench:
    runs-on: ubuntu-latest
    container: debian:bookworm
    timeout-minutes: 60
    env:
      THRESHOLD: ${{ github.event.inputs.threshold || '0.25' }}
      FILTER: ${{ github.event.inputs.filter || '' }}
      BASELINE: auto
    steps:
      - name: Tools for checkout
        run: |
          apt-get update -qq
          apt-get install -y -qq --no-install-recommends git ca-certificates make >/dev/null

      - uses: actions/checkout@v4
        with:
          fetch-depth: 1

      - name: Mark the workspace safe for git (the revision goes into the results)
        run: git config --global --add safe.directory "$GITHUB_WORKSPACE"

      - name: Install dependencies
        run: ./scripts/install-deps.sh

      - name: Restore benchmark history
        uses: actions/cache/restore@v4
        with:
          path: reports/out/bench/history
          key: bench-history-${{ github.run_id }}-${{ github.run_attempt }}
          restore-keys: bench-history-

      - name: Machine
        run: |
          nproc; grep -m1 'model name' /proc/cpuinfo || true; uptime
          ls reports/out/bench/history 2>/dev/null | tail -n 5 || echo "no history yet"

      - name: make bench
        id: bench
        run: make bench

      - name: Save benchmark history
        if: always()
        uses: actions/cache/save@v4
        with:
          path: reports/out/bench/history
          key: bench-history-${{ github.run_id }}-${{ github.run_attempt }}

      - name: Upload report and history
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: bench-${{ github.run_id }}
          path: |
            reports/out/bench/bench.json
            reports/out/bench/bench.txt
            reports/out/bench/summary.txt
            reports/out/bench/*.tsv
            reports/out/bench/*.pdf
            reports/out/bench/*.png
            reports/out/bench/history/
          if-no-files-found: warn
          retention-days: 90

      - name: Summary
        if: always()
        run: |
          {
            echo '## DryCell nightly benchmark'
            echo '```'
            cat reports/out/bench/summary.txt 2>/dev/null || echo "no summary (the run failed before the comparison)"
            echo '```'
          } >> "$GITHUB_STEP_SUMMARY"
