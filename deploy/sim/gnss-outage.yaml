# deploy/sim/default.yaml's setting with a 10 s GNSS outage mid-flight: 60 .. 70 s of the
# estimator evaluation's 120 s flight, in the left turn (docs/estimator.md):
#   helix estimator evaluate --config deploy/sim/gnss-outage.yaml
faults:
  gnss_outage: {start: 60.0, duration: 10.0}
