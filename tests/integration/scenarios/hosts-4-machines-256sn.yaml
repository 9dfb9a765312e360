# A host plan (covernet run --netns --hosts, docs/deploy.md "Host plans") for
# swarm-256sn-4gn.yaml: four machines, the ground side and a quarter of the
# SNs on m0 with the clock (and the Discovery Server), 64 SNs on each other.
clock: m0
hosts:
  - name: m0
    agents: [ground_station, gateway, gn0-gn3, sn0-sn63]
  - name: m1
    agents: [sn64-sn127]
  - name: m2
    agents: [sn128-sn191]
  - name: m3
    agents: [sn192-sn255]
