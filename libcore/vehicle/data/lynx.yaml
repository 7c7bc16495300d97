# Westland Lynx (twin engine, four-bladed hingeless rotor modelled by its centre-spring
# equivalent). Padfield, Helicopter Flight Dynamics, Lynx configuration data (appendix 4B),
# as transcribed in the public repository plafl/helisim, src/Lynx.py ("helisim" below), and
# ../shared/reference/vehicle-data.md. Body axes: x forward, y starboard, z down, from the CG.
name: Westland Lynx
description: Reference vehicle for validation (Padfield's Lynx data set).
mass: {value: 4313.7, unit: kg, source: "Padfield Lynx data via helisim src/Lynx.py (modelo.M)"}
inertia:
  ixx: {value: 2767.1, unit: kg*m^2, source: "helisim Lynx.py Ixx"}
  iyy: {value: 13904.5, unit: kg*m^2, source: "helisim Lynx.py Iyy"}
  izz: {value: 12208.8, unit: kg*m^2, source: "helisim Lynx.py Izz"}
  ixz: {value: 2034.8, unit: kg*m^2, source: "helisim Lynx.py Ixz (tensor [Ixx 0 -Ixz; 0 Iyy 0; -Ixz 0 Izz])"}
main_rotor:
  blades: {value: 4, unit: "-", source: "helisim Lynx.py rotor.Nb"}
  radius: {value: 6.4, unit: m, source: "helisim Lynx.py rotor.R"}
  chord: {value: 0.391, unit: m, source: "helisim Lynx.py rotor.c"}
  omega: {value: 35.63, unit: rad/s, source: "helisim Lynx.py motor.Omi (rotor speed)"}
  lift_slope: {value: 6.0, unit: 1/rad, source: "helisim Lynx.py rotor.a0"}
  twist: {value: -0.14, unit: rad, source: "helisim Lynx.py rotor.tht (linear twist)"}
  delta0: {value: 0.009, unit: "-", source: "helisim Lynx.py rotor.de0"}
  delta2: {value: 37.983, unit: "-", source: "helisim Lynx.py rotor.de2 (delta = delta0 + delta2 CT^2)"}
  flap_inertia: {value: 678.14, unit: kg*m^2, source: "helisim Lynx.py rotor.Ibe"}
  flap_spring: {value: 166352, unit: N*m/rad, source: "helisim Lynx.py rotor.Kbe (centre-spring equivalent)"}
  hinge_offset: {value: 0.0, unit: m, source: "assumed: the hingeless rotor is fully represented by the equivalent centre spring"}
  shaft_tilt: {value: 4.0, unit: deg, source: "helisim Lynx.py rotor.gas (forward)"}
  hub_position: {value: [0.0198, 0.0, -1.274], unit: m, source: "helisim Lynx.py rotor.xcg = -0.0198 (positive aft) and hR = 1.274 (above CG), converted to body axes"}
tail_rotor:
  blades: {value: 4, unit: "-", source: "vehicle-data.md: the Lynx tail rotor has four blades (not in helisim)"}
  radius: {value: 1.106, unit: m, source: "helisim Lynx.py rotor_cola.RT"}
  chord: {value: 0.18001, unit: m, source: "helisim Lynx.py rotor_cola.cT"}
  gearing: {value: 5.8, unit: "-", source: "helisim Lynx.py rotor_cola.gT"}
  lift_slope: {value: 6.0, unit: 1/rad, source: "helisim Lynx.py rotor_cola.a0T"}
  twist: {value: 0.0, unit: rad, source: "helisim Lynx.py rotor_cola.tht"}
  delta0: {value: 0.008, unit: "-", source: "helisim Lynx.py rotor_cola.de0T"}
  delta2: {value: 5.334, unit: "-", source: "helisim Lynx.py rotor_cola.de2T"}
  flap_inertia: {value: 1.08926, unit: kg*m^2, source: "helisim Lynx.py rotor_cola.IbeT"}
  flap_spring: {value: 2511.24, unit: N*m/rad, source: "helisim Lynx.py rotor_cola.KbeT"}
  tan_delta3: {value: -1.0, unit: "-", source: "helisim Lynx.py rotor_cola.k3 = tan(delta3), Padfield convention theta = theta0 + k3 beta0"}
  cant: {value: 0.0, unit: deg, source: "helisim Lynx.py rotor_cola.K"}
  hub_position: {value: [-7.66, 0.0, -1.146], unit: m, source: "helisim Lynx.py rotor_cola.lT (aft), hT (above)"}
fuselage:
  side_area: {value: 32.0, unit: m^2, source: "helisim Lynx.py fuselaje.Ss"}
  plan_area: {value: 24.0, unit: m^2, source: "helisim Lynx.py fuselaje.Sp"}
  length: {value: 12.0, unit: m, source: "helisim Lynx.py fuselaje.lf"}
  aero_centre: {value: [0.139, 0.0, 0.190], unit: m, source: "helisim Lynx.py fuselaje.xca, zca"}
  alpha: {value: [-21, -18, -15, -12, -9, -6, -3, 0, 3, 6, 9, 12, 15, 18, 21], unit: deg, source: "helisim Lynx.py FuselajeA al grid"}
  cd_alpha: {value: [.06661, .06010, .05531, .04991, .04707, .04561, .04421, .04233, .04245, .04372, .04486, .04685, .04926, .05170, .05613], unit: "-", source: "helisim Lynx.py cDa"}
  cl_alpha: {value: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], unit: "-", source: "assumed: zero; the helisim cL table is a copy of its cm table (transcription slip, see vehicle-data.md) and no second source was found"}
  cm_alpha: {value: [-.02415, -.02210, -.02015, -.01803, -.01588, -.01351, -.01074, -.00747, -.00421, -.00085, .00237, .00573, .00875, .01197, .01433], unit: "-", source: "helisim Lynx.py cm"}
  beta: {value: [-21, -18, -15, -12, -9, -6, -3, 0, 3, 6, 9, 12, 15, 18, 21], unit: deg, source: "helisim Lynx.py FuselajeA be grid"}
  cd_beta: {value: [.05532, .04096, .02863, .01842, .01040, .00464, .00116, 0, .00116, .00464, .01040, .01842, .02863, .04096, .05532], unit: "-", source: "helisim Lynx.py cDb"}
  cy_beta: {value: [.17547, .15138, .12677, .10178, .07653, .05110, .02557, 0, -.02557, -.05110, -.07653, -.10178, -.12677, -.15138, -.17547], unit: "-", source: "helisim Lynx.py cY"}
  croll_beta: {value: [-.00697, -.00472, -.00270, -.00097, 0, 0, 0, 0, 0, 0, 0, .00097, .00270, .00472, .00697], unit: "-", source: "helisim Lynx.py cl (rolling moment)"}
  cn_beta: {value: [-.01704, -.01461, -.01217, -.00974, -.00730, -.00487, -.00243, 0, .00243, .00487, .00730, .00974, .01217, .01461, .01704], unit: "-", source: "helisim Lynx.py cn"}
  cd_alpha90: {value: 0.3480, unit: "-", source: "helisim Lynx.py cDa90"}
  cd_beta90: {value: 0.4784, unit: "-", source: "helisim Lynx.py cDb90"}
  cm_90: {value: 0.03, unit: "-", source: "helisim Lynx.py cm90"}
  croll_90: {value: 0.01, unit: "-", source: "helisim Lynx.py cl90"}
  cn_90: {value: 0.1, unit: "-", source: "helisim Lynx.py cn90"}
tailplane:
  area: {value: 1.197, unit: m^2, source: "helisim Lynx.py estabilizador_horizontal.Stp"}
  incidence: {value: -1.0, unit: deg, source: "helisim Lynx.py altp0"}
  position: {value: [-7.66, 0.0, -1.146], unit: m, source: "helisim Lynx.py ltp (aft), htp (above)"}
  angle: {value: [-90, -60, -45, -30, -20, -14.53, 0, 14.53, 20, 30, 45, 60, 90], unit: deg, source: "assumed: breakpoints at the stall angle CLmax/a = 14.53 deg and a flat-plate post-stall range"}
  lift: {value: [0, -0.476, -0.55, -0.476, -0.45, -0.6, 0, 0.6, 0.45, 0.476, 0.55, 0.476, 0], unit: "-", source: "lift slope 2.3663 /rad and CLmax 0.6 from helisim Lynx.py; post-stall assumed: flat plate CN = 1.1 sin(alpha)"}
  drag: {value: [1.1, 0.83, 0.56, 0.3, 0.15, 0.06, 0.01, 0.06, 0.15, 0.3, 0.56, 0.83, 1.1], unit: "-", source: "assumed: CD0 0.01 + induced drag (aspect ratio 2.7, helisim) to stall, flat plate 1.1 sin^2(alpha) beyond"}
  stall_rounding: {value: 2.0, unit: deg, source: "assumed: the stall corner of the lift table rounded by a parabola over +-2 deg (a real section stalls gradually; keeps the model C1 for the maneuver NLP)"}
fin:
  area: {value: 1.107, unit: m^2, source: "helisim Lynx.py estabilizador_vertical.Sfn"}
  incidence: {value: 0.0, unit: deg, source: "helisim Lynx.py befn0"}
  position: {value: [-7.48, 0.0, -0.57], unit: m, source: "helisim Lynx.py lfn (aft), hfn (above)"}
  angle: {value: [-90, -60, -45, -30, -20.63, 0, 20.63, 30, 45, 60, 90], unit: deg, source: "assumed: breakpoints at the stall angle CLmax/a = 20.63 deg and a flat-plate post-stall range"}
  lift: {value: [0, -0.476, -0.55, -0.6, -0.9, 0, 0.9, 0.6, 0.55, 0.476, 0], unit: "-", source: "lift slope 2.5 /rad and CLmax 0.9 from helisim Lynx.py; post-stall assumed: flat plate CN = 1.1 sin(alpha)"}
  drag: {value: [1.1, 0.83, 0.56, 0.3, 0.13, 0.01, 0.13, 0.3, 0.56, 0.83, 1.1], unit: "-", source: "assumed: CD0 0.01 + induced drag (aspect ratio 2.7, helisim) to stall, flat plate 1.1 sin^2(alpha) beyond"}
  stall_rounding: {value: 2.0, unit: deg, source: "assumed: the stall corner of the lift table rounded by a parabola over +-2 deg (a real section stalls gradually; keeps the model C1 for the maneuver NLP)"}
downwash:
  wake_factor: {value: 2.0, unit: "-", source: "momentum theory: the fully developed far wake has twice the disc induced velocity"}
  transition: {value: 1.0, unit: m, source: "assumed: smoothing width of the wake edge"}
engines:
  count: {value: 2, unit: "-", source: "helisim Lynx.py motor.n"}
  takeoff_power: {value: 746, unit: kW, source: "helisim Lynx.py motor.Wto_0 (each, sea level)"}
  max_continuous_power: {value: 664, unit: kW, source: "helisim Lynx.py motor.Wmc_0 (each, sea level)"}
  transmission_loss: {value: 0.1, unit: "-", source: "helisim Lynx.py motor.P (main + tail rotor transmission losses)"}
  lapse_exponent: {value: 0.85, unit: "-", source: "helisim Lynx.py motor.x (available power ~ sigma^x)"}
controls:
  a1:
    min: {value: -0.15, unit: rad, source: "assumed: +-8.6 deg, wider than the helisim control mixing (+-0.1 rad at full stick)"}
    max: {value: 0.15, unit: rad, source: "assumed: as min"}
  b1:
    min: {value: -0.15, unit: rad, source: "assumed: aft cyclic range, wider than helisim (+-0.1 rad)"}
    max: {value: 0.25, unit: rad, source: "assumed: forward cyclic range for 80 m/s, wider than helisim (+-0.1 rad)"}
  theta0_mr:
    min: {value: 0.0, unit: rad, source: "assumed: helisim collective mixing starts at 0.059 rad; extended to 0 for autorotation"}
    max: {value: 0.359, unit: rad, source: "helisim Lynx.py controles: 0.059 + 0.3 at full collective"}
  theta0_tr:
    min: {value: -0.261, unit: rad, source: "helisim Lynx.py controles: -0.061 - 0.2 at full left pedal, zero collective"}
    max: {value: 0.40, unit: rad, source: "assumed: below helisim's full-pedal full-collective value -0.061 + 0.442 + 0.2 = 0.58 rad"}
