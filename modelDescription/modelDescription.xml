<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SloshingTank" guid="{6388f7ef-63a1-41fb-a480-494c6865bcb6}" description="SPH model of a small sloshing tank, shipped as an FMI 2.0 Co-Simulation FMU" generationTool="slosh 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SloshingTank" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="m2/s"><BaseUnit m="2" s="-1"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: illegal calls, invalid values, unstable steps"/>
    <Category name="logStatusWarning" description="warnings: snapshots that could not be written"/>
    <Category name="logSolver" description="per communication step: internal steps, last dt and what limited it, density deviation"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.1" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="dimension" valueReference="1" description="2: a vertical x-z slice (forces per unit width times tank.width); 3: the full tank" causality="parameter" variability="fixed" initial="exact">
      <Integer min="2" max="3" start="2"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="tank.length" valueReference="2" description="inner length of the tank along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.0113"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="tank.width" valueReference="3" description="inner breadth along y (in 2D the width the per-width forces are scaled by)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.005"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="tank.height" valueReference="4" description="inner height along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.0113"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="tank.reference_point.x" valueReference="35" description="the pivot, x (tank axes, from the inner corner x = 0): the point whose acceleration tank.acceleration gives, about which the tank turns and moment is taken" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="tank.reference_point.y" valueReference="36" description="the pivot, y (tank axes)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="tank.reference_point.z" valueReference="37" description="the pivot, z (tank axes, up from the floor z = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="fill.height" valueReference="5" description="still liquid depth" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.00565"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="fluid.density" valueReference="6" description="liquid density rho0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0" start="998"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="fluid.viscosity" valueReference="7" description="kinematic viscosity nu" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s" min="0" max="1" start="0.000001"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="fluid.sound_speed" valueReference="8" description="artificial sound speed c0; 0 = the Mach rule c0 = fluid.mach_factor sqrt(g fill.height)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" start="0"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="fluid.mach_factor" valueReference="9" description="c0 over the largest expected liquid speed (Mach rule)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" start="10"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="numerics.resolution" valueReference="33" description="a preset for the speed-accuracy trade, measured on the 2D millimetre tank (docs/accuracy.md): 0 draft, 25 particles along the tank (first-mode frequency -2.7 %, surge force +0.9 %, 2-4 s of wall time per simulated second on two cores); 1 standard, 50 (-0.7 %, +0.2 %, 12-24 s); 2 fine, 100 (-0.1 %, +0.1 %, 106-157 s); 3 custom, numerics.dx as set (the default tank's L/40: -1.3 %, +0.3 %)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="3"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="numerics.dx" valueReference="10" description="initial particle spacing (numerics.resolution = custom; a preset sets it to tank.length / its particles along the tank)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.0002825"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="numerics.h_over_dx" valueReference="11" description="smoothing length over particle spacing" causality="parameter" variability="fixed" initial="exact">
      <Real min="1" max="3" start="2"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="numerics.delta" valueReference="12" description="delta-SPH density diffusion coefficient (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.1"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="numerics.alpha" valueReference="13" description="Monaghan artificial viscosity coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="10" start="0.01"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="numerics.artificial_viscosity" valueReference="30" description="what the artificial viscosity damps: 0 the pairs' whole approach (formulation eq. 17), 1 the approach less its linear part, and at walls the normal approach only (eq. 78)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="numerics.laminar_operator" valueReference="31" description="how the laminar term discretises nu lap u: 0 Morris et al. (formulation eq. 50; half the dissipation of an irrotational flow), 1 Monaghan &amp; Cleary (eq. 79), 2 the viscous stress's divergence (eq. 92; eq. 50 by no-slip walls)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="numerics.continuity" valueReference="41" description="how the continuity equation takes the velocity divergence: 0 as formulation eq. 18, 1 renormalised (eq. 91), exact for a linear flow on any particle arrangement, so that a smooth sloshing mode makes no sound of its own (with physics.wall_images; docs/validation.md 6f)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="numerics.threads" valueReference="14" description="worker threads of this instance; 0 = every core" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="numerics.fixed_dt" valueReference="34" description="a fixed internal time step instead of the adaptive one (0 = adaptive), for convergence studies in the communication step: a step that divides every communication step makes the internal steps of runs at different steps the same; it is not held to the stability limits, and a step that goes unstable is refused" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="numerics.cfl" valueReference="38" description="acoustic CFL factor of the time step, cfl h / (c0 + |u|max) (formulation eq. 60; 0.75 is about half the default tank's measured limit of 1.4-1.5, docs/stability.md; a smaller factor takes more steps and moves the sloshing force by parts in 10^4)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="1" start="0.75"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="numerics.capillary_factor" valueReference="39" description="factor of the capillary step limit, capillary_factor sqrt(rho h^3 / (2 pi sigma)) (formulation eq. 60; 0.35 is Brackbill et al.'s limit at h = 2 dx), with surface tension on" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="1" start="0.35"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="physics.pressure" valueReference="15" description="pressure gradient term" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="physics.artificial_viscosity" valueReference="16" description="artificial viscosity term" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="physics.laminar_viscosity" valueReference="17" description="laminar viscosity term: 0 off, 1 on, 2 auto (on where the Stokes layers damp the first mode by 0.1 % or more)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="physics.body_force" valueReference="18" description="gravity and the tank's inertial force" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="output.vtk_folder" valueReference="19" description="folder for ParaView particle snapshots particles_NNNNNN.vtp, NNNNNN = t / output.vtk_interval, and their time collection particles.pvd; empty = none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="output.vtk_interval" valueReference="20" description="time between particle snapshots; 0 = none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="motion.free_decay_amplitude" valueReference="21" description="initial free-surface tilt eta = A cos(pi x / tank.length) of a free-decay test; 0 = liquid at rest" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="surface_tension.model" valueReference="22" description="surface-tension model: 0 none, 1 CSF with contact angle (formulation eqs. 25-36), 2 pairwise force (eq. 39), 3 CSF in divergence form (eq. 40), 4 auto (CSF below Bond 1e3, none above)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="4"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="surface_tension.sigma" valueReference="23" description="surface tension sigma" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="10" start="0.0728"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="surface_tension.contact_angle" valueReference="24" description="static contact angle on the walls, through the liquid, in degrees" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="180" start="90"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="surface_tension.surface_threshold" valueReference="25" description="a particle is on the free surface when the smallest eigenvalue of B_i is at or below this" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.05" max="1" start="0.75"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="surface_tension.fluid_strength" valueReference="26" description="pairwise fluid-fluid strength s_ff (N in 3D, N/m in 2D); 0 = calibrated from sigma on the lattice" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" start="0"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="surface_tension.wall_strength" valueReference="27" description="pairwise fluid-wall strength s_fw; 0 = s_ff (1 + cos theta) / 2 (Young)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" start="0"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="physics.side_walls" valueReference="28" description="friction of the front and back walls, tank.width apart, on a 2D slice (formulation eq. 76): 0 off, 1 on (2D only), 2 auto (on in 2D with no-slip walls and the laminar term where they damp the first mode by 0.1 % or more)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="physics.wall_model" valueReference="29" description="the no-slip walls' Stokes layers as a wall shear on the liquid beside them (formulation eq. 77) instead of resolved by the laminar term: 0 off, 1 on, 2 auto (on where the layer is thinner than one particle spacing)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="physics.wall_images" valueReference="40" description="the liquid's images across the tank's walls stand for the wall particles in continuity and momentum (formulation eq. 90), so that the walls' pressure does work only through the liquid's compression; false: the wall particles' extrapolated state (eqs. 48-49). For smooth sloshing (docs/validation.md 6e)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="numerics.settle" valueReference="32" description="settle the liquid at initialisation so that it starts at rest in hydrostatic equilibrium (formulation eq. 80; one first-mode period under a drag, let go over half a period more, then the clock starts at 0): 0 off, 1 on, 2 auto (on for a layer in a walled tank under gravity on from the start)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <!-- 42 --><ScalarVariable name="tank.acceleration.x" valueReference="100" description="acceleration of the tank's reference point (the pivot, tank.reference_point) relative to an inertial frame, along x (tank axes)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 43 --><ScalarVariable name="tank.acceleration.y" valueReference="101" description="acceleration of the reference point along y (tank axes; no effect in 2D)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 44 --><ScalarVariable name="tank.acceleration.z" valueReference="102" description="acceleration of the reference point along z, up (tank axes)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 45 --><ScalarVariable name="tank.angle.x" valueReference="103" description="roll: the tank's attitude angle about its x axis; tank to world R = Rz(angle.z) Ry(angle.y) Rx(angle.x), which turns gravity into tank axes (must be 0 in 2D)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 46 --><ScalarVariable name="tank.angle.y" valueReference="104" description="pitch: the attitude angle about y; positive lowers the +x end (gravity in tank axes g (sin, 0, -cos))" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 47 --><ScalarVariable name="tank.angle.z" valueReference="105" description="yaw: the attitude angle about z (must be 0 in 2D)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 48 --><ScalarVariable name="tank.angular_velocity.x" valueReference="106" description="angular velocity of the tank about x (tank axes, about the pivot; must be 0 in 2D)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- 49 --><ScalarVariable name="tank.angular_velocity.y" valueReference="107" description="angular velocity about y (tank axes)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- 50 --><ScalarVariable name="tank.angular_velocity.z" valueReference="108" description="angular velocity about z (tank axes; must be 0 in 2D)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- 51 --><ScalarVariable name="tank.angular_acceleration.x" valueReference="109" description="angular acceleration of the tank about x (tank axes; must be 0 in 2D)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- 52 --><ScalarVariable name="tank.angular_acceleration.y" valueReference="110" description="angular acceleration about y (tank axes)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- 53 --><ScalarVariable name="tank.angular_acceleration.z" valueReference="111" description="angular acceleration about z (tank axes; must be 0 in 2D)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- 54 --><ScalarVariable name="force.x" valueReference="200" description="total force of the liquid on the tank along x, mean over the last communication step (its impulse / the step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 55 --><ScalarVariable name="force.y" valueReference="201" description="total force of the liquid on the tank along y, mean over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 56 --><ScalarVariable name="force.z" valueReference="202" description="total force of the liquid on the tank along z, mean over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 57 --><ScalarVariable name="sloshing_force.x" valueReference="203" description="force.x minus that of the liquid frozen rigid at its centre of mass at t = 0, m (g - a_c) (formulation eq. 82), mean over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 58 --><ScalarVariable name="sloshing_force.y" valueReference="204" description="force.y minus that of the liquid frozen rigid" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 59 --><ScalarVariable name="sloshing_force.z" valueReference="205" description="force.z minus that of the liquid frozen rigid" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 60 --><ScalarVariable name="moment.x" valueReference="206" description="moment of the liquid's force about the pivot tank.reference_point, x (tank axes), mean over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 61 --><ScalarVariable name="moment.y" valueReference="207" description="moment of the liquid's force about the pivot, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 62 --><ScalarVariable name="moment.z" valueReference="208" description="moment of the liquid's force about the pivot, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 63 --><ScalarVariable name="kinetic_energy" valueReference="209" description="kinetic energy of the liquid relative to the tank" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 64 --><ScalarVariable name="probe_left.elevation" valueReference="210" description="free-surface elevation above the still level 5 % of the length in from the left wall (x = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 65 --><ScalarVariable name="probe_right.elevation" valueReference="211" description="free-surface elevation above the still level 5 % of the length in from the right wall" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 66 --><ScalarVariable name="solver.dt" valueReference="212" description="size of the last internal time step" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 67 --><ScalarVariable name="solver.steps" valueReference="213" description="internal time steps since the start" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 68 --><ScalarVariable name="energy.internal" valueReference="214" description="internal (compression) energy of the weakly compressible liquid, sum m e(rho)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 69 --><ScalarVariable name="work.pressure" valueReference="215" description="work of the pressure forces on the liquid since the start (liquid and wall neighbours)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 70 --><ScalarVariable name="work.compression" valueReference="216" description="internal energy the continuity equation put into the liquid since the start; with work.pressure it cancels in the liquid, their sum is what the walls and the discretisation exchange" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 71 --><ScalarVariable name="work.artificial_viscosity" valueReference="217" description="work of the artificial viscosity since the start (&lt;= 0: its dissipation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 72 --><ScalarVariable name="work.laminar_viscosity" valueReference="218" description="work of the laminar viscosity since the start (&lt;= 0: its dissipation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 73 --><ScalarVariable name="work.surface_tension" valueReference="219" description="work of the surface-tension force since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 74 --><ScalarVariable name="work.tank_motion" valueReference="220" description="work of the tank's motion on the liquid since the start: its inertial forces (eq. 82) and gravity turning in tank axes" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 75 --><ScalarVariable name="work.density_diffusion" valueReference="221" description="internal energy the delta-SPH density diffusion put into the liquid since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 76 --><ScalarVariable name="work.side_walls" valueReference="223" description="work of the 2D slice's front and back walls (physics.side_walls) on the liquid since the start (&lt;= 0 over a period: their dissipation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 77 --><ScalarVariable name="work.wall_model" valueReference="224" description="work of the modelled Stokes layers of the tank's walls (physics.wall_model) on the liquid since the start (&lt;= 0 over a period: their dissipation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 78 --><ScalarVariable name="energy.budget_residual" valueReference="222" description="change of kinetic + potential + internal energy since the start minus the sum of the works: the time integration's share" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 79 --><ScalarVariable name="force_instant.x" valueReference="225" description="force.x at the communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 80 --><ScalarVariable name="force_instant.y" valueReference="226" description="force.y at the communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 81 --><ScalarVariable name="force_instant.z" valueReference="227" description="force.z at the communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 82 --><ScalarVariable name="sloshing_force_instant.x" valueReference="228" description="sloshing_force.x at the communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 83 --><ScalarVariable name="sloshing_force_instant.y" valueReference="229" description="sloshing_force.y at the communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 84 --><ScalarVariable name="sloshing_force_instant.z" valueReference="230" description="sloshing_force.z at the communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 85 --><ScalarVariable name="moment_instant.x" valueReference="231" description="moment.x at the communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 86 --><ScalarVariable name="moment_instant.y" valueReference="232" description="moment.y at the communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 87 --><ScalarVariable name="moment_instant.z" valueReference="233" description="moment.z at the communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 88 --><ScalarVariable name="sloshing_moment.x" valueReference="234" description="moment.x minus that of the liquid frozen rigid as it stood at t = 0, m r_c x (g - a) - I dw/dt - w x (I w) about the pivot (formulation eq. 82), mean over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 89 --><ScalarVariable name="sloshing_moment.y" valueReference="235" description="moment.y minus that of the liquid frozen rigid" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 90 --><ScalarVariable name="sloshing_moment.z" valueReference="236" description="moment.z minus that of the liquid frozen rigid" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 91 --><ScalarVariable name="sloshing_moment_instant.x" valueReference="237" description="sloshing_moment.x at the communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 92 --><ScalarVariable name="sloshing_moment_instant.y" valueReference="238" description="sloshing_moment.y at the communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 93 --><ScalarVariable name="sloshing_moment_instant.z" valueReference="239" description="sloshing_moment.z at the communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
