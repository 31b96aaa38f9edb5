<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SpacecraftBus" guid="{fc3be416-21cd-7b17-f996-8af46a87a5c6}" description="Rigid spacecraft bus with quaternion attitude (RK4, substeps of at most 1 ms, inputs held over each step) to couple with a deployable mechanism: force and torque in at the attachment point, the attachment frame&apos;s angular velocity, angular acceleration and acceleration out (SPEC section 4)" generationTool="screwfmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SpacecraftBus" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m/s">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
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
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="mass" valueReference="0" description="Mass of the bus" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[1]" valueReference="1" description="Inertia tensor of the bus about its centre of mass, in B: elements I_xx, I_yy, I_zz, I_xy, I_yz, I_zx (tensor elements: products of inertia carry the minus sign); symmetric positive definite; component 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="800.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[2]" valueReference="2" description="Inertia tensor of the bus about its centre of mass, in B: elements I_xx, I_yy, I_zz, I_xy, I_yz, I_zx (tensor elements: products of inertia carry the minus sign); symmetric positive definite; component 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="900.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[3]" valueReference="3" description="Inertia tensor of the bus about its centre of mass, in B: elements I_xx, I_yy, I_zz, I_xy, I_yz, I_zx (tensor elements: products of inertia carry the minus sign); symmetric positive definite; component 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[4]" valueReference="4" description="Inertia tensor of the bus about its centre of mass, in B: elements I_xx, I_yy, I_zz, I_xy, I_yz, I_zx (tensor elements: products of inertia carry the minus sign); symmetric positive definite; component 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[5]" valueReference="5" description="Inertia tensor of the bus about its centre of mass, in B: elements I_xx, I_yy, I_zz, I_xy, I_yz, I_zx (tensor elements: products of inertia carry the minus sign); symmetric positive definite; component 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia[6]" valueReference="6" description="Inertia tensor of the bus about its centre of mass, in B: elements I_xx, I_yy, I_zz, I_xy, I_yz, I_zx (tensor elements: products of inertia carry the minus sign); symmetric positive definite; component 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="attach[1]" valueReference="7" description="Attachment point (origin of B, where the mechanism&apos;s base is mounted) relative to the bus&apos;s centre of mass, in B; component 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="attach[2]" valueReference="8" description="Attachment point (origin of B, where the mechanism&apos;s base is mounted) relative to the bus&apos;s centre of mass, in B; component 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="attach[3]" valueReference="9" description="Attachment point (origin of B, where the mechanism&apos;s base is mounted) relative to the bus&apos;s centre of mass, in B; component 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_start[1]" valueReference="10" description="Initial angular velocity of B relative to I, in B; component 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_start[2]" valueReference="11" description="Initial angular velocity of B relative to I, in B; component 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_start[3]" valueReference="12" description="Initial angular velocity of B relative to I, in B; component 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quaternion_start[1]" valueReference="13" description="Initial attitude (w, x, y, z): rotation from B to I; normalized at initialization (must be finite and non-zero); component 1" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="quaternion_start[2]" valueReference="14" description="Initial attitude (w, x, y, z): rotation from B to I; normalized at initialization (must be finite and non-zero); component 2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quaternion_start[3]" valueReference="15" description="Initial attitude (w, x, y, z): rotation from B to I; normalized at initialization (must be finite and non-zero); component 3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quaternion_start[4]" valueReference="16" description="Initial attitude (w, x, y, z): rotation from B to I; normalized at initialization (must be finite and non-zero); component 4" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="force[1]" valueReference="17" description="Force applied to the bus at the attachment point, in B; held over each step, as the step&apos;s mean. Connect the mechanism&apos;s base.meanBiasForce when load.* carry its mean mass properties (momentum-exact), or its base.biasForce (sampled), or base.force with load.* = 0; component 1" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="force[2]" valueReference="18" description="Force applied to the bus at the attachment point, in B; held over each step, as the step&apos;s mean. Connect the mechanism&apos;s base.meanBiasForce when load.* carry its mean mass properties (momentum-exact), or its base.biasForce (sampled), or base.force with load.* = 0; component 2" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="force[3]" valueReference="19" description="Force applied to the bus at the attachment point, in B; held over each step, as the step&apos;s mean. Connect the mechanism&apos;s base.meanBiasForce when load.* carry its mean mass properties (momentum-exact), or its base.biasForce (sampled), or base.force with load.* = 0; component 3" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="torque[1]" valueReference="20" description="Torque about the attachment point applied to the bus, in B; held over each step, as the step&apos;s mean. Connect the mechanism&apos;s base.meanBiasTorque when load.* carry its mean mass properties (momentum-exact), or its base.biasTorque (sampled), or base.torque with load.* = 0; component 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="torque[2]" valueReference="21" description="Torque about the attachment point applied to the bus, in B; held over each step, as the step&apos;s mean. Connect the mechanism&apos;s base.meanBiasTorque when load.* carry its mean mass properties (momentum-exact), or its base.biasTorque (sampled), or base.torque with load.* = 0; component 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="torque[3]" valueReference="22" description="Torque about the attachment point applied to the bus, in B; held over each step, as the step&apos;s mean. Connect the mechanism&apos;s base.meanBiasTorque when load.* carry its mean mass properties (momentum-exact), or its base.biasTorque (sampled), or base.torque with load.* = 0; component 3" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="load.mass" valueReference="23" description="Mass of a rigid load the bus integrates with itself (connect the mechanism&apos;s mass; then force/torque must be its bias wrench); held over each step; 0 with load.com and load.inertia 0: no load" causality="input" variability="continuous">
      <Real unit="kg" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="load.com[1]" valueReference="24" description="Centre of mass of the rigid load relative to the attachment point, in B (connect the mechanism&apos;s meanCom, or com); held over each step; component 1" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="load.com[2]" valueReference="25" description="Centre of mass of the rigid load relative to the attachment point, in B (connect the mechanism&apos;s meanCom, or com); held over each step; component 2" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="load.com[3]" valueReference="26" description="Centre of mass of the rigid load relative to the attachment point, in B (connect the mechanism&apos;s meanCom, or com); held over each step; component 3" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="load.inertia[1]" valueReference="27" description="Inertia tensor of the rigid load about the attachment point, in B: elements I_xx, I_yy, I_zz, I_xy, I_yz, I_zx (tensor elements, as the mechanism&apos;s meanInertia or inertia outputs, which connect to it); held over each step; bus + load must be positive definite; component 1" causality="input" variability="continuous">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="load.inertia[2]" valueReference="28" description="Inertia tensor of the rigid load about the attachment point, in B: elements I_xx, I_yy, I_zz, I_xy, I_yz, I_zx (tensor elements, as the mechanism&apos;s meanInertia or inertia outputs, which connect to it); held over each step; bus + load must be positive definite; component 2" causality="input" variability="continuous">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="load.inertia[3]" valueReference="29" description="Inertia tensor of the rigid load about the attachment point, in B: elements I_xx, I_yy, I_zz, I_xy, I_yz, I_zx (tensor elements, as the mechanism&apos;s meanInertia or inertia outputs, which connect to it); held over each step; bus + load must be positive definite; component 3" causality="input" variability="continuous">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="load.inertia[4]" valueReference="30" description="Inertia tensor of the rigid load about the attachment point, in B: elements I_xx, I_yy, I_zz, I_xy, I_yz, I_zx (tensor elements, as the mechanism&apos;s meanInertia or inertia outputs, which connect to it); held over each step; bus + load must be positive definite; component 4" causality="input" variability="continuous">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="load.inertia[5]" valueReference="31" description="Inertia tensor of the rigid load about the attachment point, in B: elements I_xx, I_yy, I_zz, I_xy, I_yz, I_zx (tensor elements, as the mechanism&apos;s meanInertia or inertia outputs, which connect to it); held over each step; bus + load must be positive definite; component 5" causality="input" variability="continuous">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="load.inertia[6]" valueReference="32" description="Inertia tensor of the rigid load about the attachment point, in B: elements I_xx, I_yy, I_zz, I_xy, I_yz, I_zx (tensor elements, as the mechanism&apos;s meanInertia or inertia outputs, which connect to it); held over each step; bus + load must be positive definite; component 6" causality="input" variability="continuous">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[1]" valueReference="33" description="Angular velocity of B relative to I, in B (connect to the mechanism&apos;s base.omega); component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega[2]" valueReference="34" description="Angular velocity of B relative to I, in B (connect to the mechanism&apos;s base.omega); component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega[3]" valueReference="35" description="Angular velocity of B relative to I, in B (connect to the mechanism&apos;s base.omega); component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[1]" valueReference="36" description="Angular acceleration of B relative to I, in B, at this time under the inputs held over the last step (at initialization: the start inputs), the load&apos;s mass properties included; connect to base.alpha; component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[2]" valueReference="37" description="Angular acceleration of B relative to I, in B, at this time under the inputs held over the last step (at initialization: the start inputs), the load&apos;s mass properties included; connect to base.alpha; component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[3]" valueReference="38" description="Angular acceleration of B relative to I, in B, at this time under the inputs held over the last step (at initialization: the start inputs), the load&apos;s mass properties included; connect to base.alpha; component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="accel[1]" valueReference="39" description="Inertial acceleration of the attachment point, in B, at this time under the inputs held over the last step (at initialization: the start inputs), the load&apos;s mass properties included; connect to base.accel; component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="accel[2]" valueReference="40" description="Inertial acceleration of the attachment point, in B, at this time under the inputs held over the last step (at initialization: the start inputs), the load&apos;s mass properties included; connect to base.accel; component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="accel[3]" valueReference="41" description="Inertial acceleration of the attachment point, in B, at this time under the inputs held over the last step (at initialization: the start inputs), the load&apos;s mass properties included; connect to base.accel; component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="quaternion[1]" valueReference="42" description="Attitude (w, x, y, z): unit quaternion of the rotation from B to I; component 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="quaternion[2]" valueReference="43" description="Attitude (w, x, y, z): unit quaternion of the rotation from B to I; component 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="quaternion[3]" valueReference="44" description="Attitude (w, x, y, z): unit quaternion of the rotation from B to I; component 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="quaternion[4]" valueReference="45" description="Attitude (w, x, y, z): unit quaternion of the rotation from B to I; component 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="position[1]" valueReference="46" description="Position of the bus&apos;s centre of mass, in I (the origin at the start time); component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position[2]" valueReference="47" description="Position of the bus&apos;s centre of mass, in I (the origin at the start time); component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position[3]" valueReference="48" description="Position of the bus&apos;s centre of mass, in I (the origin at the start time); component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[1]" valueReference="49" description="Velocity of the bus&apos;s centre of mass, in I (zero at the start time); component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[2]" valueReference="50" description="Velocity of the bus&apos;s centre of mass, in I (zero at the start time); component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[3]" valueReference="51" description="Velocity of the bus&apos;s centre of mass, in I (zero at the start time); component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="attach.position[1]" valueReference="52" description="Position of the attachment point (B&apos;s origin), in I; component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="attach.position[2]" valueReference="53" description="Position of the attachment point (B&apos;s origin), in I; component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="attach.position[3]" valueReference="54" description="Position of the attachment point (B&apos;s origin), in I; component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="attach.velocity[1]" valueReference="55" description="Velocity of the attachment point (B&apos;s origin), in I; component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="attach.velocity[2]" valueReference="56" description="Velocity of the attachment point (B&apos;s origin), in I; component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="attach.velocity[3]" valueReference="57" description="Velocity of the attachment point (B&apos;s origin), in I; component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="momentum[1]" valueReference="58" description="Linear momentum of the bus, in I; component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="momentum[2]" valueReference="59" description="Linear momentum of the bus, in I; component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="momentum[3]" valueReference="60" description="Linear momentum of the bus, in I; component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="angularMomentum[1]" valueReference="61" description="Angular momentum of the bus alone about I&apos;s origin, in I (add the mechanism&apos;s for the total); component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="angularMomentum[2]" valueReference="62" description="Angular momentum of the bus alone about I&apos;s origin, in I (add the mechanism&apos;s for the total); component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="angularMomentum[3]" valueReference="63" description="Angular momentum of the bus alone about I&apos;s origin, in I (add the mechanism&apos;s for the total); component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="kineticEnergy" valueReference="64" description="Kinetic energy of the bus alone (translation and rotation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="34" dependencies="11 12 13"/>
      <Unknown index="35" dependencies="11 12 13"/>
      <Unknown index="36" dependencies="11 12 13"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33"/>
      <Unknown index="43" dependencies="14 15 16 17"/>
      <Unknown index="44" dependencies="14 15 16 17"/>
      <Unknown index="45" dependencies="14 15 16 17"/>
      <Unknown index="46" dependencies="14 15 16 17"/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies="8 9 10 14 15 16 17"/>
      <Unknown index="54" dependencies="8 9 10 14 15 16 17"/>
      <Unknown index="55" dependencies="8 9 10 14 15 16 17"/>
      <Unknown index="56" dependencies="8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="57" dependencies="8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="58" dependencies="8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="59" dependencies="1"/>
      <Unknown index="60" dependencies="1"/>
      <Unknown index="61" dependencies="1"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 11 12 13 14 15 16 17"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 11 12 13 14 15 16 17"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 11 12 13 14 15 16 17"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 11 12 13"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
