# The default scenario with the generated crinkled-Mylar mock-up (leosim assets, seed 7) instead of
# the smooth box: every facet of the folded foil glints on its own under the sun.
extends: default.yaml
name: crinkled_mylar
mockup:
  look:
    model: ../../assets/mockup/mylar_bus.glb
    materials: {mylar: mylar, aluminium: aluminium}
