<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TripleSLE" guid="{31a798a0-37de-67a8-e5a5-bd946146d23b}" description="Triple scissor-like-element deployable unit (Sun et al. 2014), motion-driven inverse dynamics by screw theory" generationTool="screwfmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TripleSLE" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="2" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m/s">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg.m2/s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, mobility and state-machine events"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="2.0" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="driveMode" valueReference="0" description="0: motion-driven (inverse dynamics); 1: torque-driven (forward dynamics under torque_in and the drive model, with end stops)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="l" valueReference="1" description="Half link length (a link is 2l between its end joints), &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="l1" valueReference="2" description="Hub offset: hub centre to its joints along the side" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="3" description="Link section width along the joint axis, &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="h" valueReference="4" description="Link section height in the plane of the SLE, &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="m_link" valueReference="5" description="Mass of one link (uniform bar), &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="m_hub" valueReference="6" description="Mass of one hub (point mass)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="0.025"/>
    </ScalarVariable>
    <ScalarVariable name="g[1]" valueReference="7" description="Gravity, x component in the world frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="g[2]" valueReference="8" description="Gravity, y component in the world frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="g[3]" valueReference="9" description="Gravity, z component in the world frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="-9.8"/>
    </ScalarVariable>
    <ScalarVariable name="angle_start" valueReference="10" description="Initial drive angle beta when driveMode = 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1.5707963267948966" start="0.10000000000000009"/>
    </ScalarVariable>
    <ScalarVariable name="speed_start" valueReference="11" description="Initial drive rate dbeta/dt when driveMode = 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="damping" valueReference="12" description="Viscous damping at the drive joint: torque -damping*speed (driveMode = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="coulomb" valueReference="13" description="Coulomb friction torque at the drive joint: -coulomb*sign(speed) while moving, sticking at rest while the other torques are within +-coulomb (driveMode = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="spring_stiffness" valueReference="14" description="Torsion spring at the drive joint: torque spring_preload - spring_stiffness*(angle - spring_reference) (driveMode = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="spring_preload" valueReference="15" description="Torsion spring torque at spring_reference (driveMode = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="spring_reference" valueReference="16" description="Drive angle at which the spring torque is spring_preload (driveMode = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="restitution" valueReference="17" description="Coefficient of restitution at the stops: the rate reverses, scaled by it (the deployment stop when stopMode = 1, the folded stop always)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="angle_min" valueReference="18" description="Folded end stop of beta (rebounds with restitution), in (0, beta_max) (driveMode = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1.5707963267948966" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="beta_max" valueReference="19" description="Deployment end stop of beta (latch or rebound per stopMode), &lt; pi/2 (driveMode = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1.5707963267948966" start="1.55"/>
    </ScalarVariable>
    <ScalarVariable name="stopMode" valueReference="20" description="At the deployment stop (driveMode = 1): 0 latch (stays deployed, deployed turns true), 1 rebound with restitution" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="angle_in" valueReference="21" description="Prescribed drive angle beta (driveMode = 0), admissible (0, pi/2) rad" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1.5707963267948966" start="0.10000000000000009"/>
    </ScalarVariable>
    <ScalarVariable name="speed_in" valueReference="22" description="Prescribed drive rate dbeta/dt (driveMode = 0)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="accel_in" valueReference="23" description="Prescribed drive acceleration (driveMode = 0)" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="torque_in" valueReference="24" description="Applied drive torque (driveMode = 1)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="base.omega[1]" valueReference="25" description="Angular velocity of the base, relative to an inertial frame, base frame B, component 1 (0: fixed base)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="base.omega[2]" valueReference="26" description="Angular velocity of the base, relative to an inertial frame, base frame B, component 2 (0: fixed base)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="base.omega[3]" valueReference="27" description="Angular velocity of the base, relative to an inertial frame, base frame B, component 3 (0: fixed base)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="base.alpha[1]" valueReference="28" description="Angular acceleration of the base, relative to an inertial frame, base frame B, component 1 (0: fixed base)" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="base.alpha[2]" valueReference="29" description="Angular acceleration of the base, relative to an inertial frame, base frame B, component 2 (0: fixed base)" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="base.alpha[3]" valueReference="30" description="Angular acceleration of the base, relative to an inertial frame, base frame B, component 3 (0: fixed base)" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="base.accel[1]" valueReference="31" description="Linear acceleration of the base frame&apos;s origin, relative to an inertial frame, base frame B, component 1 (0: fixed base)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="base.accel[2]" valueReference="32" description="Linear acceleration of the base frame&apos;s origin, relative to an inertial frame, base frame B, component 2 (0: fixed base)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="base.accel[3]" valueReference="33" description="Linear acceleration of the base frame&apos;s origin, relative to an inertial frame, base frame B, component 3 (0: fixed base)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="angle" valueReference="34" description="Drive angle beta (rad)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="35" description="Drive rate dbeta/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="accel" valueReference="36" description="Drive acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="torque" valueReference="37" description="Drive torque: required (driveMode = 0), or applied (driveMode = 1: torque_in plus the drive model&apos;s damping, friction and spring torques, without the end stops&apos; impulses); power = torque * speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="kineticEnergy" valueReference="38" description="Kinetic energy of the mechanism" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="potentialEnergy" valueReference="39" description="Potential energy of gravity, zero at the base&apos;s origin (the drive spring&apos;s energy is not included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="dof" valueReference="40" description="Mobility from the screw constraint rank at the initial configuration (or a regular one near it when that is singular)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="deployed" valueReference="41" description="Latched at the deployment stop (driveMode = 1, stopMode = 0); false otherwise" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="latchImpulse" valueReference="42" description="Generalized impulse of the last end-stop event (latch or rebound), m(beta) times the jump of dbeta/dt (driveMode = 1); 0 before the first" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="latchEnergy" valueReference="43" description="Kinetic energy dissipated at the last end-stop event (latch: all of it; rebound: the fraction 1 - restitution^2) (driveMode = 1); 0 before the first" causality="output" variability="discrete" initial="calculated">
      <Real unit="J" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="events" valueReference="44" description="Number of events so far (driveMode = 1): latches, rebounds, and with Coulomb friction the drive sticking or breaking loose inside a step (not at the start or at a change of torque_in, where the integrator restarts in the right state)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="body.hub0.position[1]" valueReference="45" description="hub0: centre of mass position in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub0.position[2]" valueReference="46" description="hub0: centre of mass position in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub0.position[3]" valueReference="47" description="hub0: centre of mass position in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub0.orientation[1]" valueReference="48" description="hub0: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub0.orientation[2]" valueReference="49" description="hub0: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub0.orientation[3]" valueReference="50" description="hub0: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub0.orientation[4]" valueReference="51" description="hub0: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub0.velocity[1]" valueReference="52" description="hub0: centre of mass velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub0.velocity[2]" valueReference="53" description="hub0: centre of mass velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub0.velocity[3]" valueReference="54" description="hub0: centre of mass velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub0.omega[1]" valueReference="55" description="hub0: angular velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub0.omega[2]" valueReference="56" description="hub0: angular velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub0.omega[3]" valueReference="57" description="hub0: angular velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub0.acceleration[1]" valueReference="58" description="hub0: centre of mass acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub0.acceleration[2]" valueReference="59" description="hub0: centre of mass acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub0.acceleration[3]" valueReference="60" description="hub0: centre of mass acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub0.alpha[1]" valueReference="61" description="hub0: angular acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub0.alpha[2]" valueReference="62" description="hub0: angular acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub0.alpha[3]" valueReference="63" description="hub0: angular acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub1.position[1]" valueReference="64" description="hub1: centre of mass position in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub1.position[2]" valueReference="65" description="hub1: centre of mass position in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub1.position[3]" valueReference="66" description="hub1: centre of mass position in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub1.orientation[1]" valueReference="67" description="hub1: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub1.orientation[2]" valueReference="68" description="hub1: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub1.orientation[3]" valueReference="69" description="hub1: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub1.orientation[4]" valueReference="70" description="hub1: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub1.velocity[1]" valueReference="71" description="hub1: centre of mass velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub1.velocity[2]" valueReference="72" description="hub1: centre of mass velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub1.velocity[3]" valueReference="73" description="hub1: centre of mass velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub1.omega[1]" valueReference="74" description="hub1: angular velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub1.omega[2]" valueReference="75" description="hub1: angular velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub1.omega[3]" valueReference="76" description="hub1: angular velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub1.acceleration[1]" valueReference="77" description="hub1: centre of mass acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub1.acceleration[2]" valueReference="78" description="hub1: centre of mass acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub1.acceleration[3]" valueReference="79" description="hub1: centre of mass acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub1.alpha[1]" valueReference="80" description="hub1: angular acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub1.alpha[2]" valueReference="81" description="hub1: angular acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub1.alpha[3]" valueReference="82" description="hub1: angular acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub2.position[1]" valueReference="83" description="hub2: centre of mass position in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub2.position[2]" valueReference="84" description="hub2: centre of mass position in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub2.position[3]" valueReference="85" description="hub2: centre of mass position in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub2.orientation[1]" valueReference="86" description="hub2: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub2.orientation[2]" valueReference="87" description="hub2: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub2.orientation[3]" valueReference="88" description="hub2: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub2.orientation[4]" valueReference="89" description="hub2: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub2.velocity[1]" valueReference="90" description="hub2: centre of mass velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub2.velocity[2]" valueReference="91" description="hub2: centre of mass velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub2.velocity[3]" valueReference="92" description="hub2: centre of mass velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub2.omega[1]" valueReference="93" description="hub2: angular velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub2.omega[2]" valueReference="94" description="hub2: angular velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub2.omega[3]" valueReference="95" description="hub2: angular velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub2.acceleration[1]" valueReference="96" description="hub2: centre of mass acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub2.acceleration[2]" valueReference="97" description="hub2: centre of mass acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub2.acceleration[3]" valueReference="98" description="hub2: centre of mass acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub2.alpha[1]" valueReference="99" description="hub2: angular acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub2.alpha[2]" valueReference="100" description="hub2: angular acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub2.alpha[3]" valueReference="101" description="hub2: angular acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub3.position[1]" valueReference="102" description="hub3: centre of mass position in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub3.position[2]" valueReference="103" description="hub3: centre of mass position in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub3.position[3]" valueReference="104" description="hub3: centre of mass position in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub3.orientation[1]" valueReference="105" description="hub3: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub3.orientation[2]" valueReference="106" description="hub3: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub3.orientation[3]" valueReference="107" description="hub3: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub3.orientation[4]" valueReference="108" description="hub3: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub3.velocity[1]" valueReference="109" description="hub3: centre of mass velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub3.velocity[2]" valueReference="110" description="hub3: centre of mass velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub3.velocity[3]" valueReference="111" description="hub3: centre of mass velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub3.omega[1]" valueReference="112" description="hub3: angular velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub3.omega[2]" valueReference="113" description="hub3: angular velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub3.omega[3]" valueReference="114" description="hub3: angular velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub3.acceleration[1]" valueReference="115" description="hub3: centre of mass acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub3.acceleration[2]" valueReference="116" description="hub3: centre of mass acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub3.acceleration[3]" valueReference="117" description="hub3: centre of mass acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub3.alpha[1]" valueReference="118" description="hub3: angular acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub3.alpha[2]" valueReference="119" description="hub3: angular acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub3.alpha[3]" valueReference="120" description="hub3: angular acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub4.position[1]" valueReference="121" description="hub4: centre of mass position in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub4.position[2]" valueReference="122" description="hub4: centre of mass position in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub4.position[3]" valueReference="123" description="hub4: centre of mass position in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub4.orientation[1]" valueReference="124" description="hub4: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub4.orientation[2]" valueReference="125" description="hub4: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub4.orientation[3]" valueReference="126" description="hub4: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub4.orientation[4]" valueReference="127" description="hub4: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub4.velocity[1]" valueReference="128" description="hub4: centre of mass velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub4.velocity[2]" valueReference="129" description="hub4: centre of mass velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub4.velocity[3]" valueReference="130" description="hub4: centre of mass velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub4.omega[1]" valueReference="131" description="hub4: angular velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub4.omega[2]" valueReference="132" description="hub4: angular velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub4.omega[3]" valueReference="133" description="hub4: angular velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub4.acceleration[1]" valueReference="134" description="hub4: centre of mass acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub4.acceleration[2]" valueReference="135" description="hub4: centre of mass acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub4.acceleration[3]" valueReference="136" description="hub4: centre of mass acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub4.alpha[1]" valueReference="137" description="hub4: angular acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub4.alpha[2]" valueReference="138" description="hub4: angular acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub4.alpha[3]" valueReference="139" description="hub4: angular acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub5.position[1]" valueReference="140" description="hub5: centre of mass position in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub5.position[2]" valueReference="141" description="hub5: centre of mass position in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub5.position[3]" valueReference="142" description="hub5: centre of mass position in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub5.orientation[1]" valueReference="143" description="hub5: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub5.orientation[2]" valueReference="144" description="hub5: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub5.orientation[3]" valueReference="145" description="hub5: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub5.orientation[4]" valueReference="146" description="hub5: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.hub5.velocity[1]" valueReference="147" description="hub5: centre of mass velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub5.velocity[2]" valueReference="148" description="hub5: centre of mass velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub5.velocity[3]" valueReference="149" description="hub5: centre of mass velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub5.omega[1]" valueReference="150" description="hub5: angular velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub5.omega[2]" valueReference="151" description="hub5: angular velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub5.omega[3]" valueReference="152" description="hub5: angular velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub5.acceleration[1]" valueReference="153" description="hub5: centre of mass acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub5.acceleration[2]" valueReference="154" description="hub5: centre of mass acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub5.acceleration[3]" valueReference="155" description="hub5: centre of mass acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub5.alpha[1]" valueReference="156" description="hub5: angular acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub5.alpha[2]" valueReference="157" description="hub5: angular acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.hub5.alpha[3]" valueReference="158" description="hub5: angular acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link6.position[1]" valueReference="159" description="link6: centre of mass position in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.link6.position[2]" valueReference="160" description="link6: centre of mass position in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.link6.position[3]" valueReference="161" description="link6: centre of mass position in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.link6.orientation[1]" valueReference="162" description="link6: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link6.orientation[2]" valueReference="163" description="link6: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link6.orientation[3]" valueReference="164" description="link6: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link6.orientation[4]" valueReference="165" description="link6: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link6.velocity[1]" valueReference="166" description="link6: centre of mass velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link6.velocity[2]" valueReference="167" description="link6: centre of mass velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link6.velocity[3]" valueReference="168" description="link6: centre of mass velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link6.omega[1]" valueReference="169" description="link6: angular velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link6.omega[2]" valueReference="170" description="link6: angular velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link6.omega[3]" valueReference="171" description="link6: angular velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link6.acceleration[1]" valueReference="172" description="link6: centre of mass acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link6.acceleration[2]" valueReference="173" description="link6: centre of mass acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link6.acceleration[3]" valueReference="174" description="link6: centre of mass acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link6.alpha[1]" valueReference="175" description="link6: angular acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link6.alpha[2]" valueReference="176" description="link6: angular acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link6.alpha[3]" valueReference="177" description="link6: angular acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link7.position[1]" valueReference="178" description="link7: centre of mass position in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.link7.position[2]" valueReference="179" description="link7: centre of mass position in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.link7.position[3]" valueReference="180" description="link7: centre of mass position in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.link7.orientation[1]" valueReference="181" description="link7: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link7.orientation[2]" valueReference="182" description="link7: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link7.orientation[3]" valueReference="183" description="link7: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link7.orientation[4]" valueReference="184" description="link7: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link7.velocity[1]" valueReference="185" description="link7: centre of mass velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link7.velocity[2]" valueReference="186" description="link7: centre of mass velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link7.velocity[3]" valueReference="187" description="link7: centre of mass velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link7.omega[1]" valueReference="188" description="link7: angular velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link7.omega[2]" valueReference="189" description="link7: angular velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link7.omega[3]" valueReference="190" description="link7: angular velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link7.acceleration[1]" valueReference="191" description="link7: centre of mass acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link7.acceleration[2]" valueReference="192" description="link7: centre of mass acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link7.acceleration[3]" valueReference="193" description="link7: centre of mass acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link7.alpha[1]" valueReference="194" description="link7: angular acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link7.alpha[2]" valueReference="195" description="link7: angular acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link7.alpha[3]" valueReference="196" description="link7: angular acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link8.position[1]" valueReference="197" description="link8: centre of mass position in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.link8.position[2]" valueReference="198" description="link8: centre of mass position in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.link8.position[3]" valueReference="199" description="link8: centre of mass position in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.link8.orientation[1]" valueReference="200" description="link8: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link8.orientation[2]" valueReference="201" description="link8: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link8.orientation[3]" valueReference="202" description="link8: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link8.orientation[4]" valueReference="203" description="link8: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link8.velocity[1]" valueReference="204" description="link8: centre of mass velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link8.velocity[2]" valueReference="205" description="link8: centre of mass velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link8.velocity[3]" valueReference="206" description="link8: centre of mass velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link8.omega[1]" valueReference="207" description="link8: angular velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link8.omega[2]" valueReference="208" description="link8: angular velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link8.omega[3]" valueReference="209" description="link8: angular velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link8.acceleration[1]" valueReference="210" description="link8: centre of mass acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link8.acceleration[2]" valueReference="211" description="link8: centre of mass acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link8.acceleration[3]" valueReference="212" description="link8: centre of mass acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link8.alpha[1]" valueReference="213" description="link8: angular acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link8.alpha[2]" valueReference="214" description="link8: angular acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link8.alpha[3]" valueReference="215" description="link8: angular acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link9.position[1]" valueReference="216" description="link9: centre of mass position in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.link9.position[2]" valueReference="217" description="link9: centre of mass position in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.link9.position[3]" valueReference="218" description="link9: centre of mass position in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.link9.orientation[1]" valueReference="219" description="link9: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link9.orientation[2]" valueReference="220" description="link9: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link9.orientation[3]" valueReference="221" description="link9: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link9.orientation[4]" valueReference="222" description="link9: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link9.velocity[1]" valueReference="223" description="link9: centre of mass velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link9.velocity[2]" valueReference="224" description="link9: centre of mass velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link9.velocity[3]" valueReference="225" description="link9: centre of mass velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link9.omega[1]" valueReference="226" description="link9: angular velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link9.omega[2]" valueReference="227" description="link9: angular velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link9.omega[3]" valueReference="228" description="link9: angular velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link9.acceleration[1]" valueReference="229" description="link9: centre of mass acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link9.acceleration[2]" valueReference="230" description="link9: centre of mass acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link9.acceleration[3]" valueReference="231" description="link9: centre of mass acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link9.alpha[1]" valueReference="232" description="link9: angular acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link9.alpha[2]" valueReference="233" description="link9: angular acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link9.alpha[3]" valueReference="234" description="link9: angular acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link10.position[1]" valueReference="235" description="link10: centre of mass position in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.link10.position[2]" valueReference="236" description="link10: centre of mass position in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.link10.position[3]" valueReference="237" description="link10: centre of mass position in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.link10.orientation[1]" valueReference="238" description="link10: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link10.orientation[2]" valueReference="239" description="link10: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link10.orientation[3]" valueReference="240" description="link10: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link10.orientation[4]" valueReference="241" description="link10: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link10.velocity[1]" valueReference="242" description="link10: centre of mass velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link10.velocity[2]" valueReference="243" description="link10: centre of mass velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link10.velocity[3]" valueReference="244" description="link10: centre of mass velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link10.omega[1]" valueReference="245" description="link10: angular velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link10.omega[2]" valueReference="246" description="link10: angular velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link10.omega[3]" valueReference="247" description="link10: angular velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link10.acceleration[1]" valueReference="248" description="link10: centre of mass acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link10.acceleration[2]" valueReference="249" description="link10: centre of mass acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link10.acceleration[3]" valueReference="250" description="link10: centre of mass acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link10.alpha[1]" valueReference="251" description="link10: angular acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link10.alpha[2]" valueReference="252" description="link10: angular acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link10.alpha[3]" valueReference="253" description="link10: angular acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link11.position[1]" valueReference="254" description="link11: centre of mass position in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.link11.position[2]" valueReference="255" description="link11: centre of mass position in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.link11.position[3]" valueReference="256" description="link11: centre of mass position in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.link11.orientation[1]" valueReference="257" description="link11: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link11.orientation[2]" valueReference="258" description="link11: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link11.orientation[3]" valueReference="259" description="link11: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link11.orientation[4]" valueReference="260" description="link11: unit quaternion (w, x, y, z) of the body frame in the world frame, w &gt;= 0, component 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body.link11.velocity[1]" valueReference="261" description="link11: centre of mass velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link11.velocity[2]" valueReference="262" description="link11: centre of mass velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link11.velocity[3]" valueReference="263" description="link11: centre of mass velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link11.omega[1]" valueReference="264" description="link11: angular velocity in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link11.omega[2]" valueReference="265" description="link11: angular velocity in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link11.omega[3]" valueReference="266" description="link11: angular velocity in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.link11.acceleration[1]" valueReference="267" description="link11: centre of mass acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link11.acceleration[2]" valueReference="268" description="link11: centre of mass acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link11.acceleration[3]" valueReference="269" description="link11: centre of mass acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link11.alpha[1]" valueReference="270" description="link11: angular acceleration in the world frame, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link11.alpha[2]" valueReference="271" description="link11: angular acceleration in the world frame, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.link11.alpha[3]" valueReference="272" description="link11: angular acceleration in the world frame, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="base.force[1]" valueReference="273" description="force the mechanism exerts on the base, base frame B, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="base.force[2]" valueReference="274" description="force the mechanism exerts on the base, base frame B, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="base.force[3]" valueReference="275" description="force the mechanism exerts on the base, base frame B, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="base.torque[1]" valueReference="276" description="torque about B&apos;s origin the mechanism exerts on the base, base frame B, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="base.torque[2]" valueReference="277" description="torque about B&apos;s origin the mechanism exerts on the base, base frame B, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="base.torque[3]" valueReference="278" description="torque about B&apos;s origin the mechanism exerts on the base, base frame B, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="base.biasForce[1]" valueReference="279" description="the part of base.force not proportional to the base&apos;s accelerations: base.force at base.alpha = 0, base.accel = 0 (for a bus that integrates the mechanism&apos;s rigid inertia with its own), base frame B, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="base.biasForce[2]" valueReference="280" description="the part of base.force not proportional to the base&apos;s accelerations: base.force at base.alpha = 0, base.accel = 0 (for a bus that integrates the mechanism&apos;s rigid inertia with its own), base frame B, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="base.biasForce[3]" valueReference="281" description="the part of base.force not proportional to the base&apos;s accelerations: base.force at base.alpha = 0, base.accel = 0 (for a bus that integrates the mechanism&apos;s rigid inertia with its own), base frame B, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="base.biasTorque[1]" valueReference="282" description="the part of base.torque not proportional to the base&apos;s accelerations: base.torque at base.alpha = 0, base.accel = 0, base frame B, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="base.biasTorque[2]" valueReference="283" description="the part of base.torque not proportional to the base&apos;s accelerations: base.torque at base.alpha = 0, base.accel = 0, base frame B, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="base.biasTorque[3]" valueReference="284" description="the part of base.torque not proportional to the base&apos;s accelerations: base.torque at base.alpha = 0, base.accel = 0, base frame B, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="mass" valueReference="285" description="mass of the mechanism (every body but the base) (kg)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="com[1]" valueReference="286" description="centre of mass of the mechanism, base frame B, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="com[2]" valueReference="287" description="centre of mass of the mechanism, base frame B, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="com[3]" valueReference="288" description="centre of mass of the mechanism, base frame B, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="comRate[1]" valueReference="289" description="rate of the centre of mass relative to B, base frame B, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="comRate[2]" valueReference="290" description="rate of the centre of mass relative to B, base frame B, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="comRate[3]" valueReference="291" description="rate of the centre of mass relative to B, base frame B, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[1]" valueReference="292" description="inertia tensor of the mechanism about B&apos;s origin, base frame B, elements (I_xx, I_yy, I_zz, I_xy, I_yz, I_zx) (products of inertia carry the minus sign), component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[2]" valueReference="293" description="inertia tensor of the mechanism about B&apos;s origin, base frame B, elements (I_xx, I_yy, I_zz, I_xy, I_yz, I_zx) (products of inertia carry the minus sign), component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[3]" valueReference="294" description="inertia tensor of the mechanism about B&apos;s origin, base frame B, elements (I_xx, I_yy, I_zz, I_xy, I_yz, I_zx) (products of inertia carry the minus sign), component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[4]" valueReference="295" description="inertia tensor of the mechanism about B&apos;s origin, base frame B, elements (I_xx, I_yy, I_zz, I_xy, I_yz, I_zx) (products of inertia carry the minus sign), component 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[5]" valueReference="296" description="inertia tensor of the mechanism about B&apos;s origin, base frame B, elements (I_xx, I_yy, I_zz, I_xy, I_yz, I_zx) (products of inertia carry the minus sign), component 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[6]" valueReference="297" description="inertia tensor of the mechanism about B&apos;s origin, base frame B, elements (I_xx, I_yy, I_zz, I_xy, I_yz, I_zx) (products of inertia carry the minus sign), component 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="inertiaRate[1]" valueReference="298" description="rate of the inertia tensor relative to B, elements as inertia, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <ScalarVariable name="inertiaRate[2]" valueReference="299" description="rate of the inertia tensor relative to B, elements as inertia, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <ScalarVariable name="inertiaRate[3]" valueReference="300" description="rate of the inertia tensor relative to B, elements as inertia, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <ScalarVariable name="inertiaRate[4]" valueReference="301" description="rate of the inertia tensor relative to B, elements as inertia, component 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <ScalarVariable name="inertiaRate[5]" valueReference="302" description="rate of the inertia tensor relative to B, elements as inertia, component 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <ScalarVariable name="inertiaRate[6]" valueReference="303" description="rate of the inertia tensor relative to B, elements as inertia, component 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <ScalarVariable name="momentum[1]" valueReference="304" description="linear momentum of the mechanism relative to B, base frame B, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="momentum[2]" valueReference="305" description="linear momentum of the mechanism relative to B, base frame B, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="momentum[3]" valueReference="306" description="linear momentum of the mechanism relative to B, base frame B, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="angularMomentum[1]" valueReference="307" description="angular momentum of the mechanism about B&apos;s origin relative to B, base frame B, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="angularMomentum[2]" valueReference="308" description="angular momentum of the mechanism about B&apos;s origin relative to B, base frame B, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="angularMomentum[3]" valueReference="309" description="angular momentum of the mechanism about B&apos;s origin relative to B, base frame B, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="base.meanForce[1]" valueReference="310" description="mean of base.force over the step just completed, end-stop impulses included (the momentum delivered to the base over the step divided by its length; base.force itself at initialization), base frame B, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="base.meanForce[2]" valueReference="311" description="mean of base.force over the step just completed, end-stop impulses included (the momentum delivered to the base over the step divided by its length; base.force itself at initialization), base frame B, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="base.meanForce[3]" valueReference="312" description="mean of base.force over the step just completed, end-stop impulses included (the momentum delivered to the base over the step divided by its length; base.force itself at initialization), base frame B, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="base.meanTorque[1]" valueReference="313" description="mean of base.torque over the step just completed, end-stop impulses included (base.torque itself at initialization), base frame B, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="base.meanTorque[2]" valueReference="314" description="mean of base.torque over the step just completed, end-stop impulses included (base.torque itself at initialization), base frame B, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="base.meanTorque[3]" valueReference="315" description="mean of base.torque over the step just completed, end-stop impulses included (base.torque itself at initialization), base frame B, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="base.meanBiasForce[1]" valueReference="316" description="mean of base.biasForce over the step just completed, end-stop impulses included (base.biasForce itself at initialization): connect to a bus&apos;s force in the momentum-exact effector wiring, base frame B, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="base.meanBiasForce[2]" valueReference="317" description="mean of base.biasForce over the step just completed, end-stop impulses included (base.biasForce itself at initialization): connect to a bus&apos;s force in the momentum-exact effector wiring, base frame B, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="base.meanBiasForce[3]" valueReference="318" description="mean of base.biasForce over the step just completed, end-stop impulses included (base.biasForce itself at initialization): connect to a bus&apos;s force in the momentum-exact effector wiring, base frame B, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="base.meanBiasTorque[1]" valueReference="319" description="mean of base.biasTorque over the step just completed, end-stop impulses included (base.biasTorque itself at initialization), base frame B, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="base.meanBiasTorque[2]" valueReference="320" description="mean of base.biasTorque over the step just completed, end-stop impulses included (base.biasTorque itself at initialization), base frame B, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="base.meanBiasTorque[3]" valueReference="321" description="mean of base.biasTorque over the step just completed, end-stop impulses included (base.biasTorque itself at initialization), base frame B, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="meanCom[1]" valueReference="322" description="mean centre of mass over the step just completed (com itself at initialization), base frame B, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="meanCom[2]" valueReference="323" description="mean centre of mass over the step just completed (com itself at initialization), base frame B, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="meanCom[3]" valueReference="324" description="mean centre of mass over the step just completed (com itself at initialization), base frame B, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="meanInertia[1]" valueReference="325" description="mean inertia tensor about B&apos;s origin over the step just completed (inertia itself at initialization), elements as inertia, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="meanInertia[2]" valueReference="326" description="mean inertia tensor about B&apos;s origin over the step just completed (inertia itself at initialization), elements as inertia, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="meanInertia[3]" valueReference="327" description="mean inertia tensor about B&apos;s origin over the step just completed (inertia itself at initialization), elements as inertia, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="meanInertia[4]" valueReference="328" description="mean inertia tensor about B&apos;s origin over the step just completed (inertia itself at initialization), elements as inertia, component 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="meanInertia[5]" valueReference="329" description="mean inertia tensor about B&apos;s origin over the step just completed (inertia itself at initialization), elements as inertia, component 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="meanInertia[6]" valueReference="330" description="mean inertia tensor about B&apos;s origin over the step just completed (inertia itself at initialization), elements as inertia, component 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="triangle.side" valueReference="331" description="Side of the equilateral triangle of hub centres, 2 l1 + 2 l sin(beta) (deployment measure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="triangle.height" valueReference="332" description="Height between the bottom and the top hubs, 2 l cos(beta) (deployment measure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="35" dependencies="22"/>
      <Unknown index="36" dependencies="23"/>
      <Unknown index="37" dependencies="24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="38" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="39" dependencies="22 23"/>
      <Unknown index="40" dependencies="22"/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies="22"/>
      <Unknown index="47" dependencies="22"/>
      <Unknown index="48" dependencies="22"/>
      <Unknown index="49" dependencies="22"/>
      <Unknown index="50" dependencies="22"/>
      <Unknown index="51" dependencies="22"/>
      <Unknown index="52" dependencies="22"/>
      <Unknown index="53" dependencies="22 23"/>
      <Unknown index="54" dependencies="22 23"/>
      <Unknown index="55" dependencies="22 23"/>
      <Unknown index="56" dependencies="22 23"/>
      <Unknown index="57" dependencies="22 23"/>
      <Unknown index="58" dependencies="22 23"/>
      <Unknown index="59" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="60" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="61" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="62" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="63" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="64" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="65" dependencies="22"/>
      <Unknown index="66" dependencies="22"/>
      <Unknown index="67" dependencies="22"/>
      <Unknown index="68" dependencies="22"/>
      <Unknown index="69" dependencies="22"/>
      <Unknown index="70" dependencies="22"/>
      <Unknown index="71" dependencies="22"/>
      <Unknown index="72" dependencies="22 23"/>
      <Unknown index="73" dependencies="22 23"/>
      <Unknown index="74" dependencies="22 23"/>
      <Unknown index="75" dependencies="22 23"/>
      <Unknown index="76" dependencies="22 23"/>
      <Unknown index="77" dependencies="22 23"/>
      <Unknown index="78" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="79" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="80" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="81" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="82" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="83" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="84" dependencies="22"/>
      <Unknown index="85" dependencies="22"/>
      <Unknown index="86" dependencies="22"/>
      <Unknown index="87" dependencies="22"/>
      <Unknown index="88" dependencies="22"/>
      <Unknown index="89" dependencies="22"/>
      <Unknown index="90" dependencies="22"/>
      <Unknown index="91" dependencies="22 23"/>
      <Unknown index="92" dependencies="22 23"/>
      <Unknown index="93" dependencies="22 23"/>
      <Unknown index="94" dependencies="22 23"/>
      <Unknown index="95" dependencies="22 23"/>
      <Unknown index="96" dependencies="22 23"/>
      <Unknown index="97" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="98" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="99" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="100" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="101" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="102" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="103" dependencies="22"/>
      <Unknown index="104" dependencies="22"/>
      <Unknown index="105" dependencies="22"/>
      <Unknown index="106" dependencies="22"/>
      <Unknown index="107" dependencies="22"/>
      <Unknown index="108" dependencies="22"/>
      <Unknown index="109" dependencies="22"/>
      <Unknown index="110" dependencies="22 23"/>
      <Unknown index="111" dependencies="22 23"/>
      <Unknown index="112" dependencies="22 23"/>
      <Unknown index="113" dependencies="22 23"/>
      <Unknown index="114" dependencies="22 23"/>
      <Unknown index="115" dependencies="22 23"/>
      <Unknown index="116" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="117" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="118" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="119" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="120" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="121" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="122" dependencies="22"/>
      <Unknown index="123" dependencies="22"/>
      <Unknown index="124" dependencies="22"/>
      <Unknown index="125" dependencies="22"/>
      <Unknown index="126" dependencies="22"/>
      <Unknown index="127" dependencies="22"/>
      <Unknown index="128" dependencies="22"/>
      <Unknown index="129" dependencies="22 23"/>
      <Unknown index="130" dependencies="22 23"/>
      <Unknown index="131" dependencies="22 23"/>
      <Unknown index="132" dependencies="22 23"/>
      <Unknown index="133" dependencies="22 23"/>
      <Unknown index="134" dependencies="22 23"/>
      <Unknown index="135" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="136" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="137" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="138" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="139" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="140" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="141" dependencies="22"/>
      <Unknown index="142" dependencies="22"/>
      <Unknown index="143" dependencies="22"/>
      <Unknown index="144" dependencies="22"/>
      <Unknown index="145" dependencies="22"/>
      <Unknown index="146" dependencies="22"/>
      <Unknown index="147" dependencies="22"/>
      <Unknown index="148" dependencies="22 23"/>
      <Unknown index="149" dependencies="22 23"/>
      <Unknown index="150" dependencies="22 23"/>
      <Unknown index="151" dependencies="22 23"/>
      <Unknown index="152" dependencies="22 23"/>
      <Unknown index="153" dependencies="22 23"/>
      <Unknown index="154" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="155" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="156" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="157" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="158" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="159" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="160" dependencies="22"/>
      <Unknown index="161" dependencies="22"/>
      <Unknown index="162" dependencies="22"/>
      <Unknown index="163" dependencies="22"/>
      <Unknown index="164" dependencies="22"/>
      <Unknown index="165" dependencies="22"/>
      <Unknown index="166" dependencies="22"/>
      <Unknown index="167" dependencies="22 23"/>
      <Unknown index="168" dependencies="22 23"/>
      <Unknown index="169" dependencies="22 23"/>
      <Unknown index="170" dependencies="22 23"/>
      <Unknown index="171" dependencies="22 23"/>
      <Unknown index="172" dependencies="22 23"/>
      <Unknown index="173" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="174" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="175" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="176" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="177" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="178" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="179" dependencies="22"/>
      <Unknown index="180" dependencies="22"/>
      <Unknown index="181" dependencies="22"/>
      <Unknown index="182" dependencies="22"/>
      <Unknown index="183" dependencies="22"/>
      <Unknown index="184" dependencies="22"/>
      <Unknown index="185" dependencies="22"/>
      <Unknown index="186" dependencies="22 23"/>
      <Unknown index="187" dependencies="22 23"/>
      <Unknown index="188" dependencies="22 23"/>
      <Unknown index="189" dependencies="22 23"/>
      <Unknown index="190" dependencies="22 23"/>
      <Unknown index="191" dependencies="22 23"/>
      <Unknown index="192" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="193" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="194" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="195" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="196" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="197" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="198" dependencies="22"/>
      <Unknown index="199" dependencies="22"/>
      <Unknown index="200" dependencies="22"/>
      <Unknown index="201" dependencies="22"/>
      <Unknown index="202" dependencies="22"/>
      <Unknown index="203" dependencies="22"/>
      <Unknown index="204" dependencies="22"/>
      <Unknown index="205" dependencies="22 23"/>
      <Unknown index="206" dependencies="22 23"/>
      <Unknown index="207" dependencies="22 23"/>
      <Unknown index="208" dependencies="22 23"/>
      <Unknown index="209" dependencies="22 23"/>
      <Unknown index="210" dependencies="22 23"/>
      <Unknown index="211" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="212" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="213" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="214" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="215" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="216" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="217" dependencies="22"/>
      <Unknown index="218" dependencies="22"/>
      <Unknown index="219" dependencies="22"/>
      <Unknown index="220" dependencies="22"/>
      <Unknown index="221" dependencies="22"/>
      <Unknown index="222" dependencies="22"/>
      <Unknown index="223" dependencies="22"/>
      <Unknown index="224" dependencies="22 23"/>
      <Unknown index="225" dependencies="22 23"/>
      <Unknown index="226" dependencies="22 23"/>
      <Unknown index="227" dependencies="22 23"/>
      <Unknown index="228" dependencies="22 23"/>
      <Unknown index="229" dependencies="22 23"/>
      <Unknown index="230" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="231" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="232" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="233" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="234" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="235" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="236" dependencies="22"/>
      <Unknown index="237" dependencies="22"/>
      <Unknown index="238" dependencies="22"/>
      <Unknown index="239" dependencies="22"/>
      <Unknown index="240" dependencies="22"/>
      <Unknown index="241" dependencies="22"/>
      <Unknown index="242" dependencies="22"/>
      <Unknown index="243" dependencies="22 23"/>
      <Unknown index="244" dependencies="22 23"/>
      <Unknown index="245" dependencies="22 23"/>
      <Unknown index="246" dependencies="22 23"/>
      <Unknown index="247" dependencies="22 23"/>
      <Unknown index="248" dependencies="22 23"/>
      <Unknown index="249" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="250" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="251" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="252" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="253" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="254" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="255" dependencies="22"/>
      <Unknown index="256" dependencies="22"/>
      <Unknown index="257" dependencies="22"/>
      <Unknown index="258" dependencies="22"/>
      <Unknown index="259" dependencies="22"/>
      <Unknown index="260" dependencies="22"/>
      <Unknown index="261" dependencies="22"/>
      <Unknown index="262" dependencies="22 23"/>
      <Unknown index="263" dependencies="22 23"/>
      <Unknown index="264" dependencies="22 23"/>
      <Unknown index="265" dependencies="22 23"/>
      <Unknown index="266" dependencies="22 23"/>
      <Unknown index="267" dependencies="22 23"/>
      <Unknown index="268" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="269" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="270" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="271" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="272" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="273" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="274" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="275" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="276" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="277" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="278" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="279" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="280" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="281" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="282" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="283" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="284" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="285" dependencies="22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies="22"/>
      <Unknown index="288" dependencies="22"/>
      <Unknown index="289" dependencies="22"/>
      <Unknown index="290" dependencies="22 23"/>
      <Unknown index="291" dependencies="22 23"/>
      <Unknown index="292" dependencies="22 23"/>
      <Unknown index="293" dependencies="22"/>
      <Unknown index="294" dependencies="22"/>
      <Unknown index="295" dependencies="22"/>
      <Unknown index="296" dependencies="22"/>
      <Unknown index="297" dependencies="22"/>
      <Unknown index="298" dependencies="22"/>
      <Unknown index="299" dependencies="22 23"/>
      <Unknown index="300" dependencies="22 23"/>
      <Unknown index="301" dependencies="22 23"/>
      <Unknown index="302" dependencies="22 23"/>
      <Unknown index="303" dependencies="22 23"/>
      <Unknown index="304" dependencies="22 23"/>
      <Unknown index="305" dependencies="22 23"/>
      <Unknown index="306" dependencies="22 23"/>
      <Unknown index="307" dependencies="22 23"/>
      <Unknown index="308" dependencies="22 23"/>
      <Unknown index="309" dependencies="22 23"/>
      <Unknown index="310" dependencies="22 23"/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies="22"/>
      <Unknown index="333" dependencies="22"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="35" dependencies="1 11 22"/>
      <Unknown index="36" dependencies="1 11 12 20 21 23"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 11 12 20 21 22 23"/>
      <Unknown index="40" dependencies="1 2 3 6 7 8 9 10 11 22"/>
      <Unknown index="41" dependencies="1 2 3 11 22"/>
      <Unknown index="42" dependencies="1 11 12 20 21"/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies="1 2 3 11 22"/>
      <Unknown index="47" dependencies="1 2 3 11 22"/>
      <Unknown index="48" dependencies="1 2 3 11 22"/>
      <Unknown index="49" dependencies="1 2 3 11 22"/>
      <Unknown index="50" dependencies="1 2 3 11 22"/>
      <Unknown index="51" dependencies="1 2 3 11 22"/>
      <Unknown index="52" dependencies="1 2 3 11 22"/>
      <Unknown index="53" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="54" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="55" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="56" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="57" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="58" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="65" dependencies="1 2 3 11 22"/>
      <Unknown index="66" dependencies="1 2 3 11 22"/>
      <Unknown index="67" dependencies="1 2 3 11 22"/>
      <Unknown index="68" dependencies="1 2 3 11 22"/>
      <Unknown index="69" dependencies="1 2 3 11 22"/>
      <Unknown index="70" dependencies="1 2 3 11 22"/>
      <Unknown index="71" dependencies="1 2 3 11 22"/>
      <Unknown index="72" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="73" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="74" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="75" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="76" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="77" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="84" dependencies="1 2 3 11 22"/>
      <Unknown index="85" dependencies="1 2 3 11 22"/>
      <Unknown index="86" dependencies="1 2 3 11 22"/>
      <Unknown index="87" dependencies="1 2 3 11 22"/>
      <Unknown index="88" dependencies="1 2 3 11 22"/>
      <Unknown index="89" dependencies="1 2 3 11 22"/>
      <Unknown index="90" dependencies="1 2 3 11 22"/>
      <Unknown index="91" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="92" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="93" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="94" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="95" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="96" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="103" dependencies="1 2 3 11 22"/>
      <Unknown index="104" dependencies="1 2 3 11 22"/>
      <Unknown index="105" dependencies="1 2 3 11 22"/>
      <Unknown index="106" dependencies="1 2 3 11 22"/>
      <Unknown index="107" dependencies="1 2 3 11 22"/>
      <Unknown index="108" dependencies="1 2 3 11 22"/>
      <Unknown index="109" dependencies="1 2 3 11 22"/>
      <Unknown index="110" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="111" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="112" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="113" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="114" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="115" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="122" dependencies="1 2 3 11 22"/>
      <Unknown index="123" dependencies="1 2 3 11 22"/>
      <Unknown index="124" dependencies="1 2 3 11 22"/>
      <Unknown index="125" dependencies="1 2 3 11 22"/>
      <Unknown index="126" dependencies="1 2 3 11 22"/>
      <Unknown index="127" dependencies="1 2 3 11 22"/>
      <Unknown index="128" dependencies="1 2 3 11 22"/>
      <Unknown index="129" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="130" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="131" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="132" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="133" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="134" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="141" dependencies="1 2 3 11 22"/>
      <Unknown index="142" dependencies="1 2 3 11 22"/>
      <Unknown index="143" dependencies="1 2 3 11 22"/>
      <Unknown index="144" dependencies="1 2 3 11 22"/>
      <Unknown index="145" dependencies="1 2 3 11 22"/>
      <Unknown index="146" dependencies="1 2 3 11 22"/>
      <Unknown index="147" dependencies="1 2 3 11 22"/>
      <Unknown index="148" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="149" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="150" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="151" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="152" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="153" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="159" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="160" dependencies="1 2 3 11 22"/>
      <Unknown index="161" dependencies="1 2 3 11 22"/>
      <Unknown index="162" dependencies="1 2 3 11 22"/>
      <Unknown index="163" dependencies="1 2 3 11 22"/>
      <Unknown index="164" dependencies="1 2 3 11 22"/>
      <Unknown index="165" dependencies="1 2 3 11 22"/>
      <Unknown index="166" dependencies="1 2 3 11 22"/>
      <Unknown index="167" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="168" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="169" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="170" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="171" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="172" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="173" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="175" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="176" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="177" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="178" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="179" dependencies="1 2 3 11 22"/>
      <Unknown index="180" dependencies="1 2 3 11 22"/>
      <Unknown index="181" dependencies="1 2 3 11 22"/>
      <Unknown index="182" dependencies="1 2 3 11 22"/>
      <Unknown index="183" dependencies="1 2 3 11 22"/>
      <Unknown index="184" dependencies="1 2 3 11 22"/>
      <Unknown index="185" dependencies="1 2 3 11 22"/>
      <Unknown index="186" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="187" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="188" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="189" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="190" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="191" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="192" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="193" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="194" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="195" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="196" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="197" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="198" dependencies="1 2 3 11 22"/>
      <Unknown index="199" dependencies="1 2 3 11 22"/>
      <Unknown index="200" dependencies="1 2 3 11 22"/>
      <Unknown index="201" dependencies="1 2 3 11 22"/>
      <Unknown index="202" dependencies="1 2 3 11 22"/>
      <Unknown index="203" dependencies="1 2 3 11 22"/>
      <Unknown index="204" dependencies="1 2 3 11 22"/>
      <Unknown index="205" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="206" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="207" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="208" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="209" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="210" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="211" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="212" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="213" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="214" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="215" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="216" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="217" dependencies="1 2 3 11 22"/>
      <Unknown index="218" dependencies="1 2 3 11 22"/>
      <Unknown index="219" dependencies="1 2 3 11 22"/>
      <Unknown index="220" dependencies="1 2 3 11 22"/>
      <Unknown index="221" dependencies="1 2 3 11 22"/>
      <Unknown index="222" dependencies="1 2 3 11 22"/>
      <Unknown index="223" dependencies="1 2 3 11 22"/>
      <Unknown index="224" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="225" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="226" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="227" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="228" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="229" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="230" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="231" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="232" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="233" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="234" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="235" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="236" dependencies="1 2 3 11 22"/>
      <Unknown index="237" dependencies="1 2 3 11 22"/>
      <Unknown index="238" dependencies="1 2 3 11 22"/>
      <Unknown index="239" dependencies="1 2 3 11 22"/>
      <Unknown index="240" dependencies="1 2 3 11 22"/>
      <Unknown index="241" dependencies="1 2 3 11 22"/>
      <Unknown index="242" dependencies="1 2 3 11 22"/>
      <Unknown index="243" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="244" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="245" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="246" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="247" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="248" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="249" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="250" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="251" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="252" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="253" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="254" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="255" dependencies="1 2 3 11 22"/>
      <Unknown index="256" dependencies="1 2 3 11 22"/>
      <Unknown index="257" dependencies="1 2 3 11 22"/>
      <Unknown index="258" dependencies="1 2 3 11 22"/>
      <Unknown index="259" dependencies="1 2 3 11 22"/>
      <Unknown index="260" dependencies="1 2 3 11 22"/>
      <Unknown index="261" dependencies="1 2 3 11 22"/>
      <Unknown index="262" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="263" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="264" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="265" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="266" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="267" dependencies="1 2 3 11 12 20 21 22 23"/>
      <Unknown index="268" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="269" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="270" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="271" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="272" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="273" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="274" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="275" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="276" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="277" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="278" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="279" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="280" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="281" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="282" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="283" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="284" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="285" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="286" dependencies="2 3 6 7"/>
      <Unknown index="287" dependencies="1 2 3 6 7 11 22"/>
      <Unknown index="288" dependencies="1 2 3 6 7 11 22"/>
      <Unknown index="289" dependencies="1 2 3 6 7 11 22"/>
      <Unknown index="290" dependencies="1 2 3 6 7 11 12 20 21 22 23"/>
      <Unknown index="291" dependencies="1 2 3 6 7 11 12 20 21 22 23"/>
      <Unknown index="292" dependencies="1 2 3 6 7 11 12 20 21 22 23"/>
      <Unknown index="293" dependencies="1 2 3 4 5 6 7 11 22"/>
      <Unknown index="294" dependencies="1 2 3 4 5 6 7 11 22"/>
      <Unknown index="295" dependencies="1 2 3 4 5 6 7 11 22"/>
      <Unknown index="296" dependencies="1 2 3 4 5 6 7 11 22"/>
      <Unknown index="297" dependencies="1 2 3 4 5 6 7 11 22"/>
      <Unknown index="298" dependencies="1 2 3 4 5 6 7 11 22"/>
      <Unknown index="299" dependencies="1 2 3 4 5 6 7 11 12 20 21 22 23"/>
      <Unknown index="300" dependencies="1 2 3 4 5 6 7 11 12 20 21 22 23"/>
      <Unknown index="301" dependencies="1 2 3 4 5 6 7 11 12 20 21 22 23"/>
      <Unknown index="302" dependencies="1 2 3 4 5 6 7 11 12 20 21 22 23"/>
      <Unknown index="303" dependencies="1 2 3 4 5 6 7 11 12 20 21 22 23"/>
      <Unknown index="304" dependencies="1 2 3 4 5 6 7 11 12 20 21 22 23"/>
      <Unknown index="305" dependencies="1 2 3 6 7 11 12 20 21 22 23"/>
      <Unknown index="306" dependencies="1 2 3 6 7 11 12 20 21 22 23"/>
      <Unknown index="307" dependencies="1 2 3 6 7 11 12 20 21 22 23"/>
      <Unknown index="308" dependencies="1 2 3 4 5 6 7 11 12 20 21 22 23"/>
      <Unknown index="309" dependencies="1 2 3 4 5 6 7 11 12 20 21 22 23"/>
      <Unknown index="310" dependencies="1 2 3 4 5 6 7 11 12 20 21 22 23"/>
      <Unknown index="311" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="312" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="313" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="314" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="315" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="316" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="317" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="318" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="319" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="320" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="321" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="322" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="323" dependencies="1 2 3 6 7 11 22"/>
      <Unknown index="324" dependencies="1 2 3 6 7 11 22"/>
      <Unknown index="325" dependencies="1 2 3 6 7 11 22"/>
      <Unknown index="326" dependencies="1 2 3 4 5 6 7 11 22"/>
      <Unknown index="327" dependencies="1 2 3 4 5 6 7 11 22"/>
      <Unknown index="328" dependencies="1 2 3 4 5 6 7 11 22"/>
      <Unknown index="329" dependencies="1 2 3 4 5 6 7 11 22"/>
      <Unknown index="330" dependencies="1 2 3 4 5 6 7 11 22"/>
      <Unknown index="331" dependencies="1 2 3 4 5 6 7 11 22"/>
      <Unknown index="332" dependencies="1 2 3 11 22"/>
      <Unknown index="333" dependencies="1 2 3 11 22"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
