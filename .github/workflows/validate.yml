# The validation as CI runs it (README.md, "In CI and on a cluster"): build tramp once, validate
# in three shards at once, merge the shards into one folder, render the report, and publish
# report.html, report.md and junit.xml as artifacts with report.md as the job summary.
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

  merge:
    needs: validate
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
      - name: Merge and report
        run: |
          git config --global --add safe.directory "$GITHUB_WORKSPACE"
          chmod +x build/release/app/tramp
          build/release/app/tramp merge out/shard-1 out/shard-2 out/shard-3 --out out/merged
          build/release/app/tramp report --out out/merged
          cat out/merged/report.md >> "$GITHUB_STEP_SUMMARY"
      - uses: actions/upload-artifact@v4
        with:
          name: report
          path: |
            out/merged/report.html
            out/merged/report.md
            out/merged/junit.xml
      # The verdict of the whole validation, after everything is published: any shard whose
      # validate exited 1 fails the workflow.
      - name: Verdict
        run: |
          failed=0
          for k in 1 2 3; do
            status=$(cat out/shard-$k/validate_status)
            echo "shard $k/3: validate exited $status"
            test "$status" -eq 0 || failed=1
          done
          exit $failed
