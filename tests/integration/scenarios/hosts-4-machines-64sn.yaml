# A host plan (covernet run --netns --hosts, docs/deploy.md "Host plans") for
# deploy/scenarios/area-swarm-64sn-4gn.yaml: four machines of 16 SNs each, the
# GNs, gateway and ground station (and so the clock and Discovery Server) on m0.
hosts:
  - name: m0
    agents: [ground_station, gateway, gn0-gn3, sn0-sn15]
  - name: m1
    agents: [sn16-sn31]
  - name: m2
    agents: [sn32-sn47]
  - name: m3
    agents: [sn48-sn63]
