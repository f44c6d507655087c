# A map gate for a robot team's repository of recordings and projects (GitLab CI). Every
# merge request re-runs each project headless and fails when a map got worse than the
# thresholds in its expectations file; GitLab shows the JUnit report in the merge request and
# keeps the products, the Markdown summary and the map picture as artifacts.
# Copy to .gitlab-ci.yml; the projects live in maps/NAME.agrimap.json beside maps/NAME.expect.json.
stages: [gate]

map-gate:
  stage: gate
  image: debian:12
  before_script:
    # The released package (docs: README, "install the .deb"); or build from a clone with
    # scripts/build.sh and set AGRIMAP_CLI=build/bin/agrimap-cli.
    - apt-get update && apt-get install -y ./agrimap_*_amd64.deb
  script:
    - |
      status=0
      for project in maps/*.agrimap.json; do
        name=$(basename "$project" .agrimap.json)
        bash docs/ci/gate.sh "$project" "maps/$name.expect.json" "gate/$name" || status=1
      done
      exit $status
  artifacts:
    when: always
    paths: [gate/]
    reports:
      junit: gate/*/check.junit.xml
