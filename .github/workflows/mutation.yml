# Mutation testing of the validation (tests/mutation/README.md): every mutant of
# tests/mutation/mutants.csv applied alone to a scratch copy, tramp rebuilt and validated cold.
# Weekly and on demand: 61 mutants; the whole table took 110 min on 2 cores shared with two or three
# builds (load 4-10, tests/mutation/README.md), about 45 min on an idle 2-core machine, well inside
# the limit below.
# Debian 12 in a container, the platform the project is built for; .ci/packages.txt is the list,
# and ccache, so restoring each mutated file rebuilds from the cache.
name: mutation

on:
  schedule:
    - cron: "17 3 * * 1"   # Mondays 03:17 UTC
  workflow_dispatch:

concurrency:
  group: mutation-${{ github.ref }}
  cancel-in-progress: true

env:
  DEBIAN_FRONTEND: noninteractive

jobs:
  mutation:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 240
    steps:
      # git before checkout: the harness copies the checkout's tracked and untracked files.
      - name: Install git
        run: apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
      - name: Install packages
        run: xargs -a .ci/packages.txt apt-get install -y -qq --no-install-recommends && apt-get install -y -qq --no-install-recommends ccache
      - name: Mutation score
        run: |
          git config --global --add safe.directory "$GITHUB_WORKSPACE"
          tests/mutation/run --out out/mutation --require-all-killed
      # The table and each mutant's checks.csv and logs, even when a mutant survived; not the
      # scratch copy and its build.
      - uses: actions/upload-artifact@v4
        if: ${{ !cancelled() }}
        with:
          name: mutation
          path: |
            out/mutation
            !out/mutation/scratch
          retention-days: 90
