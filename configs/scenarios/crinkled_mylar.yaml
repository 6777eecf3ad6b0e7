# The default scenario with the generated crinkled-Mylar mock-up (leosim assets, seed 7) instead of
# the smooth box: every facet of the folded foil glints on its own under the sun. The asset carries
# its own docking port, built from scenes/leo_bench.yaml's mockup.port (checked when this loads).
extends: default.yaml
name: crinkled_mylar
mockup:
  look:
    model: ../../assets/mockup/mylar_bus.glb
    materials: {mylar: mylar, aluminium: aluminium, port_body: port_body, retroreflective_tape: retroreflective_tape}
