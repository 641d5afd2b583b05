# The validation as CI runs it (README.md, "In CI and on a cluster"): build tramp once, validate
# in three shards at once, merge the shards into one folder, render the report, and publish
# report.html, report.md and junit.xml as artifacts with report.md as the job summary. Beside
# them, the model's speed against main's on one runner (bench_compare.csv, bench_history.csv).
# Debian 12 in a container, the platform the project is built for; .ci/packages.txt is the list.
name: validate

on:
  push:
  pull_request:
  workflow_dispatch:

concurrency:
  group: validate-${{ github.ref }}
  cancel-in-progress: true

env:
  DEBIAN_FRONTEND: noninteractive

jobs:
  build:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      # git before checkout, so the checkout is a repository and run_info.csv names the commit.
      - name: Install git
        run: apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
        with:
          fetch-depth: 0   # git describe needs the history
      - name: Install packages
        run: xargs -a .ci/packages.txt apt-get install -y -qq --no-install-recommends
      - name: Build tramp
        run: |
          git config --global --add safe.directory "$GITHUB_WORKSPACE"
          cmake --preset release -DTRAMP_BUILD_TESTS=OFF
          cmake --build --preset release --target tramp
      - uses: actions/upload-artifact@v4
        with:
          name: tramp
          path: build/release/app/tramp
          retention-days: 1

  validate:
    needs: build
    runs-on: ubuntu-latest
    container: debian:12
    strategy:
      fail-fast: false
      matrix:
        shard: [1, 2, 3]
    steps:
      - name: Install git
        run: apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
        with:
          fetch-depth: 0
      - name: Install packages
        run: xargs -a .ci/packages.txt apt-get install -y -qq --no-install-recommends
      # The binary has the checkout's path compiled in (its cases/ and git describe), the same
      # path in every job of the workflow.
      - uses: actions/download-artifact@v4
        with:
          name: tramp
          path: build/release/app
      # The converged truth is cached by a hash of its physics (OUT/converged/): a warm
      # validation takes seconds. A stale entry is never read, only unused.
      - uses: actions/cache@v4
        with:
          path: out/shard-${{ matrix.shard }}/converged
          key: truth-${{ matrix.shard }}-${{ hashFiles('cases/*.csv', 'core/**', 'model/**', 'truth/**', 'runs/metrics*') }}
          restore-keys: truth-${{ matrix.shard }}-
      - name: Validate shard ${{ matrix.shard }} of 3
        run: |
          git config --global --add safe.directory "$GITHUB_WORKSPACE"
          chmod +x build/release/app/tramp
          out=out/shard-${{ matrix.shard }}
          # Exit 1 (a check or a job failed) is a result, judged after the merge; 2 is bad input.
          status=0
          build/release/app/tramp validate -j 2 --shard ${{ matrix.shard }}/3 --out "$out" || status=$?
          echo "$status" > "$out/validate_status"
          test "$status" -le 1
      - uses: actions/upload-artifact@v4
        with:
          name: shard-${{ matrix.shard }}
          path: |
            out/shard-${{ matrix.shard }}
            !out/shard-${{ matrix.shard }}/converged
          retention-days: 3

  # The model's speed against main's (docs/cli.md, "tramp bench --against"): both tramps built on
  # this runner and their runs interleaved, so the runner's own speed cancels out. The history of
  # main's speed is kept in the Actions cache, restored here and saved again only on main.
  bench:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - name: Install git
        run: apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
        with:
          fetch-depth: 0
      - name: Install packages
        run: xargs -a .ci/packages.txt apt-get install -y -qq --no-install-recommends
      - name: Build this tramp and main's
        env:
          EVENT: ${{ github.event_name }}
          BEFORE: ${{ github.event.before }}
          BASE_REF: ${{ github.base_ref }}
        run: |
          git config --global --add safe.directory "$GITHUB_WORKSPACE"
          cmake --preset release -DTRAMP_BUILD_TESTS=OFF
          cmake --build --preset release --target tramp
          # main's tramp: the target branch of a pull request; on a push, the commit before it
          # (on main, the previous main) when there is one, else main.
          if [ "$EVENT" = pull_request ]; then
            base="origin/$BASE_REF"
          elif [ -n "$BEFORE" ] && git cat-file -e "$BEFORE^{commit}" 2>/dev/null; then
            base="$BEFORE"
          else
            base=origin/main
          fi
          git worktree add --detach ../base "$base"
          cd ../base
          cmake --preset release -DTRAMP_BUILD_TESTS=OFF
          cmake --build --preset release --target tramp
      - uses: actions/cache/restore@v4
        with:
          path: out/bench/bench_history.csv
          key: bench-history-${{ github.run_id }}
          restore-keys: bench-history-
      - name: Compare with main's tramp
        run: |
          git config --global --add safe.directory "$GITHUB_WORKSPACE"
          mkdir -p out/bench
          # Exit 1 (a scene is slower) is a result, judged after the report; 2 is bad input.
          # 15 rounds, not the default 30: the children on 1001² nodes are mostly set-up, about
          # 15 CPU seconds a round over the 16 scenes, and the comparison must stay within 5 minutes.
          status=0
          build/release/app/tramp bench --against ../base/build/release/app/tramp --rounds 15 --out out/bench || status=$?
          echo "$status" > out/bench/bench_status
          test "$status" -le 1
      - uses: actions/cache/save@v4
        if: github.event_name == 'push' && github.ref == 'refs/heads/main'
        with:
          path: out/bench/bench_history.csv
          key: bench-history-${{ github.run_id }}
      - uses: actions/upload-artifact@v4
        with:
          name: bench
          path: out/bench
          retention-days: 90

  # After the benchmark even when it failed: its failure must not hide the validation's report.
  merge:
    needs: [validate, bench]
    if: ${{ !cancelled() }}
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - name: Install git
        run: apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
        with:
          fetch-depth: 0
      - name: Install packages
        run: xargs -a .ci/packages.txt apt-get install -y -qq --no-install-recommends
      - uses: actions/download-artifact@v4
        with:
          name: tramp
          path: build/release/app
      - uses: actions/download-artifact@v4
        with:
          pattern: shard-*
          path: out
      - uses: actions/download-artifact@v4
        continue-on-error: true
        with:
          name: bench
          path: out/bench
      - name: Merge and report
        run: |
          git config --global --add safe.directory "$GITHUB_WORKSPACE"
          chmod +x build/release/app/tramp
          build/release/app/tramp merge out/shard-1 out/shard-2 out/shard-3 --out out/merged
          for table in bench_compare.csv bench_history.csv; do
            if [ -f "out/bench/$table" ]; then cp "out/bench/$table" out/merged/; fi
          done
          build/release/app/tramp report --out out/merged
          cat out/merged/report.md >> "$GITHUB_STEP_SUMMARY"
          # bench_compare.csv as a Markdown table (its 8 columns).
          {
            echo
            echo "## Speed against main (bench_compare.csv)"
            echo
            if [ -f out/merged/bench_compare.csv ]; then
              sed -e 's/,/ | /g' -e 's/^/| /' -e 's/$/ |/' -e '1a | --- | --- | --- | --- | --- | --- | --- | --- |' out/merged/bench_compare.csv
            else
              echo "No comparison: the bench job failed before writing bench_compare.csv."
            fi
          } >> "$GITHUB_STEP_SUMMARY"
      - uses: actions/upload-artifact@v4
        with:
          name: report
          path: |
            out/merged/report.html
            out/merged/report.md
            out/merged/junit.xml
            out/merged/bench_compare.csv
            out/merged/bench_history.csv
      # The verdict of the whole validation, after everything is published: any shard whose
      # validate exited 1, or a scene slower than main's, fails the workflow.
      - name: Verdict
        run: |
          failed=0
          for k in 1 2 3; do
            status=$(cat out/shard-$k/validate_status)
            echo "shard $k/3: validate exited $status"
            test "$status" -eq 0 || failed=1
          done
          status=$(cat out/bench/bench_status 2>/dev/null || echo "no status (the bench job failed)")
          echo "bench --against main exited $status"
          test "$status" = 0 || failed=1
          exit $failed
