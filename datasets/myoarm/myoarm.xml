<!-- babble's myoArm: composed by datasets/myoarm/compose.py from myo-sim 0.2.4 (MyoSuite, Apache-2.0, datasets/myoarm/LICENSE) with MuJoCo 3.17.0. -->
<mujoco model="babble-myoarm">
  <compiler angle="radian"/>

  <statistic extent="5" center="0 -1 1"/>

  <visual>
    <global elevation="-15"/>
    <headlight ambient="0.5 0.5 0.5" diffuse="0.5 0.5 0.5"/>
    <scale light="0.05" framewidth="0.005"/>
    <rgba actuator="0.7 0.4 0.4 1" actuatornegative="0.175 0.1 0.1 1" actuatorpositive="1 0 0 1"/>
  </visual>

  <default>
    <default class="myotorso">
      <joint armature="0.01" damping="0.5" limited="true"/>
      <geom contype="0" conaffinity="0" margin="0.001" rgba="0.8 0.8 0.8 1" material="mat_myotorso"/>
      <site size="0.001 0.005 0.005" group="3"/>

      <tendon limited="false" width="0.005" rgba="0.95 0.3 0.3 1"/>
      <default class="myotorso_muscle">
        <general ctrlrange="0 1" ctrllimited="true" dyntype="muscle" dynprm="0.01 0.04" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 -1 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 -1 200 0.5 1.6 1.5 1.3 1.2"/>
      </default>
      <default class="myotorso_back_wrap">
        <geom type="cylinder" group="3" rgba="0.5 0.5 0.9 0.5"/>
      </default>
      <default class="myotorso_sidesite">
        <site size="0.0005 0.005 0.005"/>
      </default>
      <default class="myotorso_wrap">
        <geom group="3" rgba="0.19 0.83 0.78 0.2"/>
      </default>
      <default class="myotorso_marker">
        <site group="4" rgba="1 0.1 0.5 0.5"/>
      </default>
      <default class="myotorso_motor">
        <general gainprm="5"/>
      </default>
      <default class="myotorso_coll">
        <geom type="capsule" contype="1" group="4" material="MatSkin_myotorso"/>
      </default>
    </default>
    <default class="myohead">
      <joint armature="0.01" damping="0.5" limited="true"/>
      <geom contype="0" conaffinity="0" margin="0.001" rgba="0.8 0.8 0.8 1" material="mat_myohead"/>
      <site size="0.001 0.005 0.005" group="3"/>

      <tendon width="0.001" rgba="0.95 0.3 0.3 1"/>
    </default>
    <default class="myohead_coll">
      <geom type="capsule" conaffinity="0" group="4" margin="0.001" rgba="0.8 0.7 0.5 0.25"/>
    </default>

    <default class="myoarm_base">
      <geom contype="0" conaffinity="0"/>

      <tendon width="0.001" rgba="0.95 0.3 0.3 41"/>
      <default class="myoarm">
        <joint armature="0.0001" damping="1.05" limited="true"/>
        <geom margin="0.001" rgba="0.8 0.8 0.8 1"/>
        <site size="0.0025 0.005 0.005" group="3"/>

        <tendon width="0.003"/>
        <default class="myoarm_muscle">
          <general ctrlrange="0 1" ctrllimited="true" dyntype="muscle" dynprm="0.01 0.04" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 -1 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 -1 200 0.5 1.6 1.5 1.3 1.2"/>
        </default>
        <default class="myohand_coll">
          <geom type="capsule" contype="1" group="4" rgba="0.8 0.7 0.5 0.8" material="MatSkin"/>
        </default>
        <default class="myoarm_coll">
          <geom type="capsule" contype="1" group="4" rgba="0.8 0.7 0.5 0.8" material="MatSkin"/>
        </default>
        <default class="myoarm_wrap">
          <geom group="3" rgba="0.19 0.83 0.78 0.2"/>
        </default>
        <default class="myoarm_marker">
          <site size="0.001 0.005 0.005" group="4" rgba="1 0.1 0.5 0.5"/>
        </default>
      </default>
      <default class="myoarm_upperarm_muscle">

        <tendon width="0.007"/>
        <general ctrlrange="0 1" ctrllimited="true" dyntype="muscle" dynprm="0.01 0.04" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 -1 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 -1 200 0.5 1.6 1.5 1.3 1.2"/>
      </default>
      <default class="myoarm_forearm_muscle">

        <tendon width="0.002"/>
        <general ctrlrange="0 1" ctrllimited="true" dyntype="muscle" dynprm="0.01 0.04" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 -1 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 -1 200 0.5 1.6 1.5 1.3 1.2"/>
      </default>
      <default class="myoarm_elbow">
        <joint armature="0.0001" damping="0.75" limited="true"/>
        <geom margin="0.001" rgba="0.8 0.8 0.8 1"/>
        <site size="0.0025 0.005 0.005" group="3"/>

        <tendon width="0.002"/>
      </default>
      <default class="myoarm_wrist">
        <joint armature="0.0001" damping="0.05" limited="true"/>
        <geom margin="0.001" rgba="0.8 0.8 0.8 1"/>
        <site size="0.0025 0.005 0.005" group="3"/>

        <tendon width="0.002"/>
      </default>
      <default class="myoarm_fingers">
        <joint armature="0.0001" damping="0.05" limited="true"/>
        <geom margin="0.001" rgba="0.8 0.8 0.8 1"/>
        <site size="0.0025 0.005 0.005" group="3"/>
      </default>
    </default>
  </default>

  <asset>
    <texture type="cube" colorspace="auto" name="tex_myotorso" builtin="flat" mark="cross" rgb1="1 1 1" rgb2="1 1 1" markrgb="1 0.9 0.9" width="127" height="762"/>
    <texture type="cube" colorspace="auto" name="tex_myohead" builtin="flat" mark="cross" rgb1="1 1 1" rgb2="1 1 1" markrgb="1 0.9 0.9" width="127" height="762"/>
    <texture type="cube" colorspace="auto" name="texgeom" builtin="flat" mark="cross" rgb1="0.7 0.7 0.7" rgb2="0.9 0.9 0.9" markrgb="1 1 1" width="127" height="762"/>
    <material name="mat_myotorso" texture="tex_myotorso" texuniform="true"/>
    <material name="MatSkin_myotorso" specular="0.2" shininess="0.1" reflectance="0.5" rgba="0.8 0.7 0.5 0.1"/>
    <material name="mat_myohead" texture="tex_myohead" texuniform="true"/>
    <material name="matscene"/>
    <material name="matfloor" texuniform="true" reflectance="0.01"/>
    <material name="matlogo"/>
    <material name="geom" texture="texgeom" texuniform="true"/>
    <material name="MatSkin" specular="0.2" shininess="0.1" reflectance="0.5" rgba="0.9 0.7 0.5 1"/>
  </asset>

  <worldbody>
    <geom name="floor" size="7 7 0.1" pos="0 0 -0.4" type="plane" contype="1" conaffinity="1" group="1" material="matfloor"/>
    <geom size="1.05 0.205" pos="0 0 -0.19" type="cylinder" contype="1" conaffinity="1" group="4"/>
    <camera name="side_view" quat="0.601501 0.371748 -0.371748 -0.601501" pos="-3 0 2.25" mode="trackcom"/>
    <camera name="front_view" quat="0.850651 0.525731 0 0" pos="0 -3 2.25" mode="trackcom"/>
    <light pos="0 -3 3" dir="0 0.707107 -0.707107" diffuse="0.5 0.5 0.5" specular="0.25 0.25 0.25" mode="trackcom"/>
    <body name="Full Body" pos="0 0 1">
      <inertial pos="0 0 1" mass="0" diaginertia="0 0 0"/>
      <site name="torso_root_attach" size="0.01"/>
      <body name="sacrum" childclass="myotorso" quat="0.5 0.5 -0.5 -0.5">
        <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="7.486" diaginertia="0.08 0.075 0.03"/>
        <site name="Ps_L1_VB_Ps_L1_VB-P2_r" pos="-0.0238 -0.008 0.0759"/>
        <site name="Ps_L1_TP_Ps_L1_TP-P2_r" pos="-0.0238 -0.008 0.0759"/>
        <site name="Ps_L1_L2_IVD_Ps_L1_L2_IVD-P2_r" pos="-0.0238 -0.008 0.0759"/>
        <site name="Ps_L2_TP_Ps_L2_TP-P2_r" pos="-0.0238 -0.008 0.0759"/>
        <site name="Ps_L2_L3_IVD_Ps_L2_L3_IVD-P2_r" pos="-0.0238 -0.008 0.0759"/>
        <site name="Ps_L3_TP_Ps_L3_TP-P2_r" pos="-0.0238 -0.008 0.0759"/>
        <site name="Ps_L3_L4_IVD_Ps_L3_L4_IVD-P2_r" pos="-0.0238 -0.008 0.0759"/>
        <site name="Ps_L4_TP_Ps_L4_TP-P2_r" pos="-0.0238 -0.008 0.0759"/>
        <site name="Ps_L4_L5_IVD_Ps_L4_L5_IVD-P2_r" pos="-0.0238 -0.008 0.0759"/>
        <site name="Ps_L5_TP_Ps_L5_TP-P2_r" pos="-0.0238 -0.008 0.0759"/>
        <site name="Ps_L5_VB_Ps_L5_VB-P2_r" pos="-0.0238 -0.008 0.0759"/>
        <site name="Ps_L1_VB_Ps_L1_VB-P2_l" pos="-0.0238 -0.008 -0.0759"/>
        <site name="Ps_L1_TP_Ps_L1_TP-P2_l" pos="-0.0238 -0.008 -0.0759"/>
        <site name="Ps_L1_L2_IVD_Ps_L1_L2_IVD-P2_l" pos="-0.0238 -0.008 -0.0759"/>
        <site name="Ps_L2_TP_Ps_L2_TP-P2_l" pos="-0.0238 -0.008 -0.0759"/>
        <site name="Ps_L2_L3_IVD_Ps_L2_L3_IVD-P2_l" pos="-0.0238 -0.008 -0.0759"/>
        <site name="Ps_L3_TP_Ps_L3_TP-P2_l" pos="-0.0238 -0.008 -0.0759"/>
        <site name="Ps_L3_L4_IVD_Ps_L3_L4_IVD-P2_l" pos="-0.0238 -0.008 -0.0759"/>
        <site name="Ps_L4_TP_Ps_L4_TP-P2_l" pos="-0.0238 -0.008 -0.0759"/>
        <site name="Ps_L4_L5_IVD_Ps_L4_L5_IVD-P2_l" pos="-0.0238 -0.008 -0.0759"/>
        <site name="Ps_L5_TP_Ps_L5_TP-P2_l" pos="-0.0238 -0.008 -0.0759"/>
        <site name="Ps_L5_VB_Ps_L5_VB-P2_l" pos="-0.0238 -0.008 -0.0759"/>
        <site name="rect_abd_rect_abd-P1_r" pos="-0.041582 -0.047476 -0.010689"/>
        <site name="rect_abd_rect_abd-P1_l" pos="-0.041582 -0.047476 0.010689"/>
        <site name="IL_L1_IL_L1-P1_r" pos="-0.15941 0.059946 0.038294"/>
        <site name="IL_L2_IL_L2-P1_r" pos="-0.150919 0.077177 0.042649"/>
        <site name="IL_L3_IL_L3-P1_r" pos="-0.13692 0.088811 0.047511"/>
        <site name="IL_L4_IL_L4-P1_r" pos="-0.131838 0.085597 0.044204"/>
        <site name="IL_L1_IL_L1-P1_l" pos="-0.15941 0.059946 -0.038294"/>
        <site name="IL_L2_IL_L2-P1_l" pos="-0.150919 0.077177 -0.042649"/>
        <site name="IL_L3_IL_L3-P1_l" pos="-0.13692 0.088811 -0.047511"/>
        <site name="IL_L4_IL_L4-P1_l" pos="-0.131838 0.085597 -0.044204"/>
        <site name="IL_R5_IL_r5_R-P1_r" pos="-0.156297 0.063318 0.038972"/>
        <site name="IL_R6_IL_r6_R-P1_r" pos="-0.14525 0.080008 0.04257"/>
        <site name="IL_R7_IL_r7_R-P1_r" pos="-0.134159 0.087356 0.04587"/>
        <site name="IL_R8_IL_r8_R-P1_r" pos="-0.137327 0.091901 0.05018"/>
        <site name="IL_R9_IL_r9_R-P1_r" pos="-0.13331 0.093884 0.05114"/>
        <site name="IL_R10_IL_r10_R-P1_r" pos="-0.130303 0.09675 0.053109"/>
        <site name="IL_R11_IL_r11_R-P1_r" pos="-0.127464 0.098957 0.05547"/>
        <site name="IL_R12_IL_r12_R-P1_r" pos="-0.124813 0.101124 0.05792"/>
        <site name="IL_R5_IL_r5_R-P1_l" pos="-0.156297 0.063318 -0.038972"/>
        <site name="IL_R6_IL_r6_R-P1_l" pos="-0.14525 0.080008 -0.04257"/>
        <site name="IL_R7_IL_r7_R-P1_l" pos="-0.134159 0.087356 -0.04587"/>
        <site name="IL_R8_IL_r8_R-P1_l" pos="-0.137327 0.091901 -0.05018"/>
        <site name="IL_R9_IL_r9_R-P1_l" pos="-0.13331 0.093884 -0.05114"/>
        <site name="IL_R10_IL_r10_R-P1_l" pos="-0.130303 0.09675 -0.05311"/>
        <site name="IL_R11_IL_r11_R-P1_l" pos="-0.127464 0.098957 -0.05547"/>
        <site name="IL_R12_IL_r12_R-P1_l" pos="-0.124813 0.101124 -0.05792"/>
        <site name="LTpL_L4_pathpoint_r" pos="-0.150501 0.066487 0.03731"/>
        <site name="LTpL_L3_pathpoint_r" pos="-0.158442 0.06649 0.0402"/>
        <site name="LTpL_L2_pathpoint_r" pos="-0.159688 0.061969 0.041946"/>
        <site name="LTpL_L1_pathpoint_r" pos="-0.161991 0.059194 0.043117"/>
        <site name="LTpL_L4_pathpoint_l" pos="-0.150501 0.066487 -0.03731"/>
        <site name="LTpL_L3_pathpoint_l" pos="-0.158442 0.06649 -0.0402"/>
        <site name="LTpL_L2_pathpoint_l" pos="-0.159688 0.061969 -0.041946"/>
        <site name="LTpL_L1_pathpoint_l" pos="-0.161991 0.059194 -0.043117"/>
        <site name="QL_post_I.1-L3_I.1-P1_r" pos="-0.12147 0.09531 0.05202"/>
        <site name="QL_post_I.2-L4_I.2-P1_r" pos="-0.11147 0.105308 0.05902"/>
        <site name="QL_post_I.2-L3_I.2-P1_r" pos="-0.11147 0.105308 0.05902"/>
        <site name="QL_post_I.2-L2_I.2-P1_r" pos="-0.11147 0.105308 0.05902"/>
        <site name="QL_post_I.3-L1_I.3-P1_r" pos="-0.10477 0.11112 0.06917"/>
        <site name="QL_post_I.3-L2_I.3-P1_r" pos="-0.10477 0.11112 0.06917"/>
        <site name="QL_post_I.3-L3_I.3-P1_r" pos="-0.10477 0.11112 0.06917"/>
        <site name="QL_post_I.1-L3_I.1-P1_l" pos="-0.12147 0.09531 -0.05202"/>
        <site name="QL_post_I.2-L4_I.2-P1_l" pos="-0.11147 0.105308 -0.05902"/>
        <site name="QL_post_I.2-L3_I.2-P1_l" pos="-0.11147 0.105308 -0.05902"/>
        <site name="QL_post_I.2-L2_I.2-P1_l" pos="-0.11147 0.105308 -0.05902"/>
        <site name="QL_post_I.3-L1_I.3-P1_l" pos="-0.10477 0.11112 -0.06917"/>
        <site name="QL_post_I.3-L2_I.3-P1_l" pos="-0.10477 0.11112 -0.06917"/>
        <site name="QL_post_I.3-L3_I.3-P1_l" pos="-0.10477 0.11112 -0.06917"/>
        <site name="QL_ant_I.2-T12_I.2-P1_r" pos="-0.11147 0.105308 0.05902"/>
        <site name="QL_ant_I.3-T12_I.3-P1_r" pos="-0.10477 0.11112 0.06917"/>
        <site name="QL_ant_I.2-12.1_I.2-P2_r" pos="-0.11147 0.105308 0.05902"/>
        <site name="QL_ant_I.3-12.1_I.3-P1_r" pos="-0.10477 0.11112 0.06917"/>
        <site name="QL_ant_I.3-12.2_I.3-P1_r" pos="-0.10477 0.11112 0.06917"/>
        <site name="QL_ant_I.3-12.3_I.3-P2_r" pos="-0.104767 0.111115 0.06917"/>
        <site name="QL_ant_I.2-T12_I.2-P1_l" pos="-0.11147 0.105308 -0.05902"/>
        <site name="QL_ant_I.3-T12_I.3-P1_l" pos="-0.10477 0.11112 -0.06917"/>
        <site name="QL_ant_I.2-12.1_I.2-P2_l" pos="-0.11147 0.105308 -0.05902"/>
        <site name="QL_ant_I.3-12.1_I.3-P1_l" pos="-0.10477 0.11112 -0.06917"/>
        <site name="QL_ant_I.3-12.2_I.3-P1_l" pos="-0.10477 0.11112 -0.06917"/>
        <site name="QL_ant_I.3-12.3_I.3-P2_l" pos="-0.104767 0.111115 -0.06917"/>
        <site name="MF_m1t.3_MF_m1t.3-P1_r" pos="-0.144573 0.075421 0.03835"/>
        <site name="MF_m2t.2_MF_m2t.2-P1_r" pos="-0.147335 0.070159 0.036849"/>
        <site name="MF_m2t.3_MF_m2t.3-P1_r" pos="-0.14972 0.056998 0.034578"/>
        <site name="MF_m3t.1_MF_m3t.1-P1_r" pos="-0.164505 0.014023 0.0171"/>
        <site name="MF_m3t.2_MF_m3t.2-P1_r" pos="-0.153875 0.032938 0.021854"/>
        <site name="MF_m3t.3_MF_m3t.3-P1_r" pos="-0.153875 0.032938 0.021854"/>
        <site name="MF_m4t.2_MF_m4t.2-P1_r" pos="-0.162292 0.020342 0.015204"/>
        <site name="MF_m4t.3_MF_m4t.3-P1_r" pos="-0.170828 0.007819 0.012722"/>
        <site name="MF_m5.laminar_MF_m5.laminar-P1_r" pos="-0.134206 0.06011 0.01238"/>
        <site name="MF_m1t.3_MF_m1t.3-P1_l" pos="-0.144573 0.075421 -0.03835"/>
        <site name="MF_m2t.2_MF_m2t.2-P1_l" pos="-0.147335 0.070159 -0.036849"/>
        <site name="MF_m2t.3_MF_m2t.3-P1_l" pos="-0.14972 0.056998 -0.034578"/>
        <site name="MF_m3t.1_MF_m3t.1-P1_l" pos="-0.164505 0.014023 -0.0171"/>
        <site name="MF_m3t.2_MF_m3t.2-P1_l" pos="-0.153875 0.032938 -0.021854"/>
        <site name="MF_m3t.3_MF_m3t.3-P1_l" pos="-0.153875 0.032938 -0.021854"/>
        <site name="MF_m4t.2_MF_m4t.2-P1_l" pos="-0.162292 0.020342 -0.015204"/>
        <site name="MF_m4t.3_MF_m4t.3-P1_l" pos="-0.170828 0.007819 -0.012722"/>
        <site name="MF_m5.laminar_MF_m5.laminar-P1_l" pos="-0.134206 0.06011 -0.01238"/>
        <site name="EO5_EO5-P2_r" pos="-0.059266 0.108414 0.11382"/>
        <site name="EO6_EO6-P2_r" pos="-0.070076 0.111137 0.10412"/>
        <site name="IO1_IO1-P2_r" pos="-0.025649 0.049609 0.12246"/>
        <site name="IO2_IO2-P2_r" pos="-0.034589 0.074567 0.12707"/>
        <site name="IO3_IO3-P2_r" pos="-0.04468 0.095659 0.12243"/>
        <site name="IO4_IO4-P2_r" pos="-0.05738 0.107899 0.11049"/>
        <site name="IO5_IO5-P2_r" pos="-0.084889 0.114154 0.09145"/>
        <site name="IO6_IO6-P2_r" pos="-0.1096 0.109856 0.0697"/>
        <site name="EO5_EO5-P2_l" pos="-0.059266 0.108414 -0.11382"/>
        <site name="EO6_EO6-P2_l" pos="-0.070076 0.111137 -0.10412"/>
        <site name="IO1_IO1-P2_l" pos="-0.025649 0.049609 -0.12246"/>
        <site name="IO2_IO2-P2_l" pos="-0.034589 0.074567 -0.12707"/>
        <site name="IO3_IO3-P2_l" pos="-0.04468 0.095659 -0.12243"/>
        <site name="IO4_IO4-P2_l" pos="-0.05738 0.107899 -0.11049"/>
        <site name="IO5_IO5-P2_l" pos="-0.084889 0.114154 -0.09145"/>
        <site name="IO6_IO6-P2_l" pos="-0.1096 0.109856 -0.0697"/>
        <site name="LTpT_T7_LTpT_t7_R-P1_r" pos="-0.131317 0.0605127 0.00027686"/>
        <site name="LTpT_T8_LTpT_t8_R-P1_r" pos="-0.142901 0.0502456 0.00037451"/>
        <site name="LTpT_T9_LTpT_t9_R-P1_r" pos="-0.165822 0.0268352 0"/>
        <site name="LTpT_T10_LTpT_t10_R-P1_r" pos="-0.164463 0.0245611 0.01072"/>
        <site name="LTpT_T11_LTpT_t11_R-P1_r" pos="-0.157649 0.0307094 0.02404"/>
        <site name="LTpT_T12_LTpT_t12_R-P1_r" pos="-0.14476 0.0488 0.02793"/>
        <site name="LTpT_R7_LTpT_r7_R-P1_r" pos="-0.13132 0.06051 0.00028"/>
        <site name="LTpT_R8_LTpT_r8_R-P1_r" pos="-0.1429 0.05025 0.00037"/>
        <site name="LTpT_R9_LTpT_r9_R-P1_r" pos="-0.16582 0.0268352 0"/>
        <site name="LTpT_R10_LTpT_r10_R-P1_r" pos="-0.16446 0.02456 0.01072"/>
        <site name="LTpT_R11_LTpT_r11_R-P1_r" pos="-0.15765 0.03071 0.02404"/>
        <site name="LTpT_R12_LTpT_r12_R-P1_r" pos="-0.14476 0.0488 0.02793"/>
        <site name="LTpT_T7_LTpT_t7_R-P1_l" pos="-0.131317 0.0605127 -0.00027686"/>
        <site name="LTpT_T8_LTpT_t8_R-P1_l" pos="-0.142901 0.0502456 -0.00037451"/>
        <site name="LTpT_T9_LTpT_t9_R-P1_l" pos="-0.165822 0.0268352 0"/>
        <site name="LTpT_T10_LTpT_t10_R-P1_l" pos="-0.164463 0.0245611 -0.01072"/>
        <site name="LTpT_T11_LTpT_t11_R-P1_l" pos="-0.157649 0.0307094 -0.02404"/>
        <site name="LTpT_T12_LTpT_t12_R-P1_l" pos="-0.14476 0.0488 0.02793"/>
        <site name="LTpT_R7_LTpT_r7_R-P1_l" pos="-0.13132 0.06051 -0.00028"/>
        <site name="LTpT_R8_LTpT_r8_R-P1_l" pos="-0.1429 0.05025 -0.00037"/>
        <site name="LTpT_R9_LTpT_r9_R-P1_l" pos="-0.16582 0.0268352 0"/>
        <site name="LTpT_R10_LTpT_r10_R-P1_l" pos="-0.16446 0.02456 -0.01072"/>
        <site name="LTpT_R11_LTpT_r11_R-P1_l" pos="-0.15765 0.03071 -0.02404"/>
        <site name="LTpT_R12_LTpT_r12_R-P1_l" pos="-0.14476 0.0488 -0.02793"/>
        <site name="LTpL_L5_pathpoint_r" pos="-0.14125 0.0738877 0.034867"/>
        <site name="LTpL_L5_pathpoint_l" pos="-0.14125 0.0738877 -0.034867"/>
        <site name="MF_m1t.2_MF_m1t.2-P1_r" pos="-0.121424 0.0839766 0.01884"/>
        <site name="MF_m2t.1_MF_m2t.1-P1_r" pos="-0.120758 0.0852181 0.02044"/>
        <site name="MF_m3s_MF_m3s-P1_r" pos="-0.121511 0.0836358 0.01742"/>
        <site name="MF_m4s_MF_m4s-P1_r" pos="-0.143689 0.0547099 0.01618"/>
        <site name="MF_m4t.1_MF_m4t.1-P1_r" pos="-0.152233 0.0415265 0.01536"/>
        <site name="MF_m5s_MF_m5s-P1_r" pos="-0.130455 0.0662703 0.01043"/>
        <site name="MF_m5t.1_MF_m5t.1-P1_r" pos="-0.174067 0.00522922 0.01003"/>
        <site name="MF_m5t.2_MF_m5t.2-P1_r" pos="-0.163116 0.0256618 0.01171"/>
        <site name="MF_m5t.3_MF_m5t.3-P1_r" pos="-0.152276 0.0425844 0.0116"/>
        <site name="MF_m4.laminar_MF_m4.laminar-P1_r" pos="-0.12536 0.0774879 0.01934"/>
        <site name="MF_m1t.2_MF_m1t.2-P1_l" pos="-0.121424 0.0839766 -0.01884"/>
        <site name="MF_m2t.1_MF_m2t.1-P1_l" pos="-0.120758 0.0852181 -0.02044"/>
        <site name="MF_m3s_MF_m3s-P1_l" pos="-0.121511 0.0836358 -0.01742"/>
        <site name="MF_m4s_MF_m4s-P1_l" pos="-0.143689 0.0547099 -0.01618"/>
        <site name="MF_m4t.1_MF_m4t.1-P1_l" pos="-0.152233 0.0415265 -0.01536"/>
        <site name="MF_m5s_MF_m5s-P1_l" pos="-0.130455 0.0662703 -0.01043"/>
        <site name="MF_m5t.1_MF_m5t.1-P1_l" pos="-0.174067 0.00522922 -0.01003"/>
        <site name="MF_m5t.2_MF_m5t.2-P1_l" pos="-0.163116 0.0256618 -0.01171"/>
        <site name="MF_m5t.3_MF_m5t.3-P1_l" pos="-0.152276 0.0425844 -0.0116"/>
        <site name="MF_m4.laminar_MF_m4.laminar-P1_l" pos="-0.12536 0.0774879 -0.01934"/>
        <site name="ercspn_r_ercspn_r-P1" pos="-0.14 0.0439 0.0436"/>
        <site name="ercspn_l_ercspn_l-P1" pos="-0.14 0.0439 -0.0436"/>
        <site name="intobl_r_intobl_r-P1" pos="-0.04 0.07 0.1157"/>
        <site name="intobl_l_intobl_l-P1" pos="-0.04 0.07 -0.1157"/>
        <site name="extobl_r_extobl_r-P1" pos="-0.03 -0.0636 0.01"/>
        <site name="extobl_l_extobl_l-P1" pos="-0.03 -0.0636 -0.01"/>
        <body name="lumbar5" pos="-0.098 0.071 0">
          <inertial pos="0.053744 0.02 0" quat="0.707107 0 0 0.707107" mass="1.824" diaginertia="0.01765 0.01219 0.00546"/>
          <geom name="back_cylinder_s" class="myotorso_back_wrap" size="0.07 0.13" pos="-0.144 0.0768 0"/>
          <geom name="pelvis_wrap" class="myotorso_wrap" size="0.05 0.05" pos="0 0.0175 0" type="cylinder" mass="0"/>
          <site name="back_cylinder_s_IL_L1_1_sidesite_r" class="myotorso_sidesite" pos="-0.0340058 0.0977894 -0.00109894"/>
          <site name="back_cylinder_s_IL_L1_1_sidesite_l" class="myotorso_sidesite" pos="-0.0340058 0.0977894 0.00109894"/>
          <site name="back_cylinder_s_IL_R5_1_sidesite_r" class="myotorso_sidesite" pos="-0.0340043 0.0759544 -0.0125701"/>
          <site name="back_cylinder_s_IL_R6_1_sidesite_r" class="myotorso_sidesite" pos="-0.0348449 0.0886841 -0.108783"/>
          <site name="back_cylinder_s_IL_R5_1_sidesite_l" class="myotorso_sidesite" pos="-0.0340043 0.0759544 0.0125701"/>
          <site name="back_cylinder_s_IL_R6_1_sidesite_l" class="myotorso_sidesite" pos="-0.0348449 0.0886841 0.108783"/>
          <site name="back_cylinder_s_LTpT_R12_4_sidesite_r" class="myotorso_sidesite" pos="-0.0411 0.1048 0.03882"/>
          <site name="back_cylinder_s_LTpT_R12_2_sidesite_r" class="myotorso_sidesite" pos="-0.03691 0.06919 0.03508"/>
          <site name="back_cylinder_s_LTpT_R12_1_sidesite_r" class="myotorso_sidesite" pos="-0.03859 0.0494129 0.0902269"/>
          <site name="back_cylinder_s_LTpT_R12_4_sidesite_l" class="myotorso_sidesite" pos="-0.0411 0.1048 -0.03882"/>
          <site name="back_cylinder_s_LTpT_R12_2_sidesite_l" class="myotorso_sidesite" pos="-0.03691 0.06919 -0.03508"/>
          <site name="back_cylinder_s_LTpT_R12_1_sidesite_l" class="myotorso_sidesite" pos="-0.03859 0.0494129 -0.0902269"/>
          <site name="back_cylinder_s_LTpL_L1_1_sidesite_r" class="myotorso_sidesite" pos="-0.0370101 0.0990854 -0.0777896"/>
          <site name="back_cylinder_s_LTpL_L1_1_sidesite_l" class="myotorso_sidesite" pos="-0.0370101 0.0990854 0.0777896"/>
          <site name="Ps_L5_TP_Ps_L5_TP-P1_r" pos="-0.00562001 0.0291398 0.02529"/>
          <site name="Ps_L5_VB_Ps_L5_VB-P1_r" pos="0.01 0.01241 0.019"/>
          <site name="Ps_L5_TP_Ps_L5_TP-P1_l" pos="-0.00562001 0.0291398 -0.02529"/>
          <site name="Ps_L5_VB_Ps_L5_VB-P1_l" pos="0.01 0.01241 -0.019"/>
          <site name="LTpT_T6_LTpT_t6_R-P1_r" pos="-0.03622 0.01615 0.00021"/>
          <site name="LTpT_R6_LTpT_r6_R-P1_r" pos="-0.03622 0.01615 0.00021"/>
          <site name="LTpT_T6_LTpT_t6_R-P1_l" pos="-0.03622 0.01615 -0.00021"/>
          <site name="LTpT_R6_LTpT_r6_R-P1_l" pos="-0.03622 0.01615 -0.00021"/>
          <site name="LTpL_L5_pathpoint_0_r" pos="-0.0103429 0.02665 0.0224"/>
          <site name="LTpL_L5_pathpoint_0_l" pos="-0.0103429 0.02665 -0.0224"/>
          <site name="MF_m1t.1_MF_m1t.1-P1_r" pos="-0.0186347 0.0369697 0.01759"/>
          <site name="MF_m2s_MF_m2s-P1_r" pos="-0.0185029 0.0376762 0.01581"/>
          <site name="MF_m5s_MF_m5s-P2_r" pos="-0.0301638 0.01539 0.00393"/>
          <site name="MF_m5t.1_MF_m5t.1-P2_r" pos="-0.03551 0.016863 0.00293"/>
          <site name="MF_m5t.2_MF_m5t.2-P2_r" pos="-0.0345516 0.0159287 0.00277"/>
          <site name="MF_m5t.3_MF_m5t.3-P2_r" pos="-0.0328228 0.015247 0.00232083"/>
          <site name="MF_m3.laminar_MF_m3.laminar-P1_r" pos="-0.0187003 0.0374421 0.01617"/>
          <site name="MF_m5.laminar_l_MF_m5.laminar-P2_r" pos="-0.0258996 0.01705 0.00564"/>
          <site name="MF_m1t.1_MF_m1t.1-P1_l" pos="-0.0186347 0.0369697 -0.01759"/>
          <site name="MF_m2s_MF_m2s-P1_l" pos="-0.0185029 0.0376762 -0.01581"/>
          <site name="MF_m5s_MF_m5s-P2_l" pos="-0.0301638 0.01539 -0.00393"/>
          <site name="MF_m5t.1_MF_m5t.1-P2_l" pos="-0.03551 0.016863 -0.00293"/>
          <site name="MF_m5t.2_MF_m5t.2-P2_l" pos="-0.0345516 0.0159287 -0.00277"/>
          <site name="MF_m5t.3_MF_m5t.3-P2_l" pos="-0.0328228 0.015247 -0.00232083"/>
          <site name="MF_m3.laminar_MF_m3.laminar-P1_l" pos="-0.0187003 0.0374421 -0.01617"/>
          <site name="MF_m5.laminar_l_MF_m5.laminar-P2_l" pos="-0.0258996 0.01705 -0.00564"/>
          <site name="lumbar_spine" class="myotorso_marker" pos="0.03 0 0"/>
          <site name="ercspn_r_ercspn_r-P2" pos="-0.055 0.11 0.0241"/>
          <site name="ercspn_l_ercspn_l-P2" pos="-0.055 0.11 -0.0241"/>
          <site name="intobl_r_intobl_r-P2" pos="0.07 0.16 0.015"/>
          <site name="intobl_l_intobl_l-P2" pos="0.07 0.16 -0.015"/>
          <site name="extobl_r_extobl_r-P2" pos="0.065 0.11 0.11"/>
          <site name="extobl_l_extobl_l-P2" pos="0.065 0.11 -0.11"/>
          <body name="Abdomen" pos="0.098 0.0711 0">
            <inertial pos="0 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
            <site name="EO1_EO1-P1_r" pos="0.0065502 0.0627431 0.03089"/>
            <site name="EO2_EO2-P2_r" pos="0.00723321 0.0329565 0.03646"/>
            <site name="EO3_EO3-P2_r" pos="0.00677141 0.0129967 0.04163"/>
            <site name="EO4_EO4-P2_r" pos="0.00695134 -0.00599564 0.04033"/>
            <site name="IO1_IO1-P1_r" pos="0.00306951 -0.0406576 0.04538"/>
            <site name="IO2_IO2-P1_r" pos="0.00068053 -0.0115304 0.05139"/>
            <site name="IO3_IO3-P1_r" pos="0.00338096 0.0293052 0.04188"/>
            <site name="EO1_EO1-P1_l" pos="0.0065502 0.0627431 -0.03089"/>
            <site name="EO2_EO2-P2_l" pos="0.00723321 0.0329565 -0.03646"/>
            <site name="EO3_EO3-P2_l" pos="0.00677141 0.0129967 -0.04163"/>
            <site name="EO4_EO4-P2_l" pos="0.00695134 -0.00599564 -0.04033"/>
            <site name="IO1_IO1-P1_l" pos="0.00306951 -0.0406576 -0.04538"/>
            <site name="IO2_IO2-P1_l" pos="0.00068053 -0.0115304 -0.05139"/>
            <site name="IO3_IO3-P1_l" pos="0.00338096 0.0293052 -0.04188"/>
          </body>
          <body name="lumbar4" pos="0.009 0.0321 0">
            <inertial pos="0.0170296 0.018 0" quat="0.707107 0 0 0.707107" mass="1.799" diaginertia="0.01643 0.01123 0.0052"/>
            <site name="Ps_L4_TP_Ps_L4_TP-P1_r" pos="-0.015649 0.0249464 0.0258768"/>
            <site name="Ps_L4_L5_IVD_Ps_L4_L5_IVD-P1_r" pos="0.00541963 0.00394754 0.0205966"/>
            <site name="Ps_L4_TP_Ps_L4_TP-P1_l" pos="-0.015649 0.0249464 -0.0258768"/>
            <site name="Ps_L4_L5_IVD_Ps_L4_L5_IVD-P1_l" pos="0.00541963 0.00394754 -0.0205966"/>
            <site name="IL_L4_IL_L4-P2_r" pos="-0.021962 0.0255823 0.0314287"/>
            <site name="IL_L4_IL_L4-P2_l" pos="-0.021962 0.0255823 -0.0314287"/>
            <site name="LTpT_T4_LTpT_t4_R-P1_r" pos="-0.0457852 0.00705986 0.00282"/>
            <site name="LTpT_T5_LTpT_t5_R-P1_r" pos="-0.0473001 0.00396965 8e-05"/>
            <site name="LTpT_T8_LTpT_t8_R-P2_r" pos="-0.0469739 0.0180443 0.00565735"/>
            <site name="LTpT_T9_LTpT_t9_R-P2_r" pos="-0.04672 0.01796 0.00748"/>
            <site name="LTpT_T10_LTpT_t10_R-P2_r" pos="-0.04672 0.01796 0.01256"/>
            <site name="LTpT_T11_LTpT_t11_R-P2_r" pos="-0.04672 0.017 0.02194"/>
            <site name="LTpT_T12_LTpT_t12_R-P2_r" pos="-0.04672 0.017 0.02524"/>
            <site name="LTpT_R4_LTpT_r4_R-P1_r" pos="-0.0457852 0.00705986 0.00282013"/>
            <site name="LTpT_R5_LTpT_r5_R-P1_r" pos="-0.0473001 0.00396965 8e-05"/>
            <site name="LTpT_R7_LTpT_r7_R-P2_r" pos="-0.0467202 0.0188294 0.00812957"/>
            <site name="LTpT_R8_LTpT_r8_R-P2_r" pos="-0.0465288 0.0181236 0.0113934"/>
            <site name="LTpT_R9_LTpT_r9_R-P2_r" pos="-0.0467202 0.0176814 0.0148901"/>
            <site name="LTpT_R10_LTpT_r10_R-P2_r" pos="-0.0466654 0.0168641 0.0194391"/>
            <site name="LTpT_R11_LTpT_r11_R-P2_r" pos="-0.0461 0.01796 0.0294188"/>
            <site name="LTpT_R12_LTpT_r12_R-P2_r" pos="-0.04672 0.0175766 0.0335072"/>
            <site name="LTpT_T4_LTpT_t4_R-P1_l" pos="-0.0457852 0.00705986 -0.00282"/>
            <site name="LTpT_T5_LTpT_t5_R-P1_l" pos="-0.0473001 0.00396965 -8e-05"/>
            <site name="LTpT_T8_LTpT_t8_R-P2_l" pos="-0.0469739 0.0180443 -0.00565735"/>
            <site name="LTpT_T9_LTpT_t9_R-P2_l" pos="-0.04672 0.01796 -0.00748"/>
            <site name="LTpT_T10_LTpT_t10_R-P2_l" pos="-0.04672 0.01796 -0.01256"/>
            <site name="LTpT_T11_LTpT_t11_R-P2_l" pos="-0.04672 0.017 -0.02194"/>
            <site name="LTpT_T12_LTpT_t12_R-P2_l" pos="-0.04672 0.017 0.02524"/>
            <site name="LTpT_R4_LTpT_r4_R-P1_l" pos="-0.0457852 0.00705986 -0.00282013"/>
            <site name="LTpT_R5_LTpT_r5_R-P1_l" pos="-0.0473001 0.00396965 -8e-05"/>
            <site name="LTpT_R7_LTpT_r7_R-P2_l" pos="-0.0467202 0.0188294 -0.00812957"/>
            <site name="LTpT_R8_LTpT_r8_R-P2_l" pos="-0.0465288 0.0181236 -0.0113934"/>
            <site name="LTpT_R9_LTpT_r9_R-P2_l" pos="-0.0467202 0.0176814 -0.0148901"/>
            <site name="LTpT_R10_LTpT_r10_R-P2_l" pos="-0.0466654 0.0168641 -0.0194391"/>
            <site name="LTpT_R11_LTpT_r11_R-P2_l" pos="-0.0461 0.01796 -0.0294188"/>
            <site name="LTpT_R12_LTpT_r12_R-P2_l" pos="-0.04672 0.0175766 -0.0335072"/>
            <site name="LTpL_L4_pathpoint_0_r" pos="-0.0203429 0.0230538 0.0224016"/>
            <site name="LTpL_L4_pathpoint_0_l" pos="-0.0203429 0.0230538 -0.0224016"/>
            <site name="QL_post_I.2-L4_L4_TP-P2_r" pos="-0.022 0.02605 0.0303"/>
            <site name="QL_post_I.2-L4_L4_TP-P2_l" pos="-0.022 0.02605 -0.0303"/>
            <site name="QL_mid_L4-12.3_quadratus_lumb_mid_L4_1-P2_r" pos="-0.0213825 0.0307 0.02806"/>
            <site name="QL_mid_L4-12.3_quadratus_lumb_mid_L4_1-P2_l" pos="-0.0213825 0.0307 -0.02806"/>
            <site name="MF_m1s_MF_m1s-P1_r" pos="-0.0309775 0.0323951 0.0174744"/>
            <site name="MF_m4s_MF_m4s-P2_r" pos="-0.0353819 -0.00021522 0.00224284"/>
            <site name="MF_m4t.1_MF_m4t.1-P2_r" pos="-0.0418025 0.00016821 0.00288018"/>
            <site name="MF_m4t.2_MF_m4t.2-P2_r" pos="-0.0428 0.00017 0.00288"/>
            <site name="MF_m4t.3_MF_m4t.3-P2_r" pos="-0.0441 0.00017 0.00288"/>
            <site name="MF_m2.laminar_MF_m2.laminar-P1_r" pos="-0.0305622 0.0335037 0.01694"/>
            <site name="MF_m4.laminar_MF_m4.laminar-P2_r" pos="-0.0321153 0.00581344 0.00694"/>
            <site name="MF_m1s_MF_m1s-P1_l" pos="-0.0309775 0.0323951 -0.0174744"/>
            <site name="MF_m4s_MF_m4s-P2_l" pos="-0.0353819 -0.00021522 -0.00224284"/>
            <site name="MF_m4t.1_MF_m4t.1-P2_l" pos="-0.0418025 0.00016821 -0.00288018"/>
            <site name="MF_m4t.2_MF_m4t.2-P2_l" pos="-0.0428 0.00017 -0.00288"/>
            <site name="MF_m4t.3_MF_m4t.3-P2_l" pos="-0.0441 0.00017 -0.00288"/>
            <site name="MF_m2.laminar_MF_m2.laminar-P1_l" pos="-0.0305622 0.0335037 -0.01694"/>
            <site name="MF_m4.laminar_MF_m4.laminar-P2_l" pos="-0.0321153 0.00581344 -0.00694"/>
            <body name="lumbar3" pos="0.0006 0.0332 0">
              <inertial pos="0.0136848 0.018 0" quat="0.707107 0 0 0.707107" mass="1.67" diaginertia="0.01608 0.01066 0.00551"/>
              <site name="Ps_L3_TP_Ps_L3_TP-P1_r" pos="-0.0245065 0.0207283 0.0282599"/>
              <site name="Ps_L3_L4_IVD_Ps_L3_L4_IVD-P1_r" pos="0.00115193 0.00621063 0.0211533"/>
              <site name="Ps_L3_TP_Ps_L3_TP-P1_l" pos="-0.0245065 0.0207283 -0.02826"/>
              <site name="Ps_L3_L4_IVD_Ps_L3_L4_IVD-P1_l" pos="0.00115193 0.00621063 -0.0211533"/>
              <site name="IL_L3_IL_L3-P2_r" pos="-0.029216 0.0199881 0.0305391"/>
              <site name="IL_L3_IL_L3-P2_l" pos="-0.029216 0.0199881 -0.0305391"/>
              <site name="LTpT_T3_LTpT_t3_R-P1_r" pos="-0.0462017 -0.00342738 0.00407"/>
              <site name="LTpT_T8_LTpT_t8_R-P3_r" pos="-0.0467497 0.0135459 0.00831636"/>
              <site name="LTpT_T9_LTpT_t9_R-P3_r" pos="-0.0464295 0.0138534 0.00968998"/>
              <site name="LTpT_T10_LTpT_t10_R-P2_0_r" pos="-0.0461 0.01403 0.01441"/>
              <site name="LTpT_T11_LTpT_t11_R-P3_r" pos="-0.0501482 0.0134888 0.020885"/>
              <site name="LTpT_T12_LTpT_t12_R-P3_r" pos="-0.0493674 0.0140564 0.0238974"/>
              <site name="LTpT_R6_LTpT_r6_R-P2_r" pos="-0.0469974 0.0147336 0.010844"/>
              <site name="LTpT_R7_LTpT_r7_R-P2_0_r" pos="-0.0461005 0.0141694 0.0128553"/>
              <site name="LTpT_R8_LTpT_r8_R-P2_0_r" pos="-0.0459248 0.0135047 0.0160395"/>
              <site name="LTpT_R9_LTpT_r9_R-P2_0_r" pos="-0.0461005 0.0130235 0.0195821"/>
              <site name="LTpT_R10_LTpT_r10_R-P2_0_r" pos="-0.0460454 0.012674 0.023454"/>
              <site name="LTpT_R11_LTpT_r11_R-P3_r" pos="-0.0461 0.0139338 0.0325773"/>
              <site name="LTpT_R12_LTpT_r12_R-P2_0_r" pos="-0.0461 0.0136439 0.0358736"/>
              <site name="LTpT_T3_LTpT_t3_R-P1_l" pos="-0.0462017 -0.00342738 -0.00407"/>
              <site name="LTpT_T8_LTpT_t8_R-P3_l" pos="-0.0467497 0.0135459 -0.00831636"/>
              <site name="LTpT_T9_LTpT_t9_R-P3_l" pos="-0.0464295 0.0138534 -0.00969"/>
              <site name="LTpT_T10_LTpT_t10_R-P2_0_l" pos="-0.0461 0.01403 -0.01441"/>
              <site name="LTpT_T11_LTpT_t11_R-P3_l" pos="-0.0501482 0.0134888 -0.020885"/>
              <site name="LTpT_T12_LTpT_t12_R-P3_l" pos="-0.0493674 0.0140564 0.0238974"/>
              <site name="LTpT_R6_LTpT_r6_R-P2_l" pos="-0.0469974 0.0147336 -0.010844"/>
              <site name="LTpT_R7_LTpT_r7_R-P2_0_l" pos="-0.0461005 0.0141694 -0.0128553"/>
              <site name="LTpT_R8_LTpT_r8_R-P2_0_l" pos="-0.0459248 0.0135047 -0.0160395"/>
              <site name="LTpT_R9_LTpT_r9_R-P2_0_l" pos="-0.0461005 0.0130235 -0.0195821"/>
              <site name="LTpT_R10_LTpT_r10_R-P2_0_l" pos="-0.0460454 0.012674 -0.023454"/>
              <site name="LTpT_R11_LTpT_r11_R-P3_l" pos="-0.0461 0.0139338 -0.0325773"/>
              <site name="LTpT_R12_LTpT_r12_R-P2_0_l" pos="-0.0461 0.0136439 -0.0358736"/>
              <site name="LTpL_L3_pathpoint_0_r" pos="-0.0291611 0.01963 0.01961"/>
              <site name="LTpL_L3_pathpoint_0_l" pos="-0.0291611 0.01963 -0.01961"/>
              <site name="QL_post_I.1-L3_L3_TP-P2_r" pos="-0.029 0.01963 0.0303"/>
              <site name="QL_post_I.2-L3_L3_TP-P2_r" pos="-0.029 0.01963 0.0303"/>
              <site name="QL_post_I.3-L3_L3_TP-P2_r" pos="-0.029 0.01963 0.0303"/>
              <site name="QL_post_I.1-L3_L3_TP-P2_l" pos="-0.029 0.01963 -0.0303"/>
              <site name="QL_post_I.2-L3_L3_TP-P2_l" pos="-0.029 0.01963 -0.0303"/>
              <site name="QL_post_I.3-L3_L3_TP-P2_l" pos="-0.029 0.01963 -0.0303"/>
              <site name="QL_mid_L3-12.3_quadratus_lumb_mid_L3_1-P2_r" pos="-0.0293616 0.0217307 0.03038"/>
              <site name="QL_mid_L3-12.2_quadratus_lumb_mid_L3_2-P3_r" pos="-0.02936 0.02173 0.03038"/>
              <site name="QL_mid_L3-12.1_quadratus_lumb_mid_L3_3-P3_r" pos="-0.02936 0.02173 0.03038"/>
              <site name="QL_mid_L3-12.3_quadratus_lumb_mid_L3_1-P2_l" pos="-0.0293616 0.0217307 -0.03038"/>
              <site name="QL_mid_L3-12.2_quadratus_lumb_mid_L3_2-P3_l" pos="-0.02936 0.02173 -0.03038"/>
              <site name="QL_mid_L3-12.1_quadratus_lumb_mid_L3_3-P3_l" pos="-0.02936 0.02173 -0.03038"/>
              <site name="MF_m3s_MF_m3s-P2_r" pos="-0.0371949 -0.00645328 0.00290733"/>
              <site name="MF_m3t.1_MF_m3t.1-P2_r" pos="-0.04338 -0.0102252 0.00166214"/>
              <site name="MF_m3t.2_MF_m3t.2-P2_r" pos="-0.04336 -0.01023 0.00266"/>
              <site name="MF_m3t.3_MF_m3t.3-P2_r" pos="-0.04336 -0.01023 0.00266"/>
              <site name="MF_m1.laminar_MF_m1.laminar-P1_r" pos="-0.0387085 0.02527 0.01691"/>
              <site name="MF_m3.laminar_MF_m3.laminar-P2_r" pos="-0.0359442 0.00069045 0.00635"/>
              <site name="MF_m3s_MF_m3s-P2_l" pos="-0.0371949 -0.00645328 -0.00290733"/>
              <site name="MF_m3t.1_MF_m3t.1-P2_l" pos="-0.04338 -0.0102252 -0.00166214"/>
              <site name="MF_m3t.2_MF_m3t.2-P2_l" pos="-0.04336 -0.01023 -0.00266"/>
              <site name="MF_m3t.3_MF_m3t.3-P2_l" pos="-0.04336 -0.01023 -0.00266"/>
              <site name="MF_m1.laminar_MF_m1.laminar-P1_l" pos="-0.0387085 0.02527 -0.01691"/>
              <site name="MF_m3.laminar_MF_m3.laminar-P2_l" pos="-0.0359442 0.00069045 -0.00635"/>
              <body name="lumbar2" pos="-0.0067 0.0351 0">
                <inertial pos="0.0245272 0.018 0" quat="0.707107 0 0 0.707107" mass="1.689" diaginertia="0.01682 0.01091 0.00591"/>
                <site name="Ps_L2_TP_Ps_L2_TP-P1_r" pos="-0.0216214 0.014587 0.022249"/>
                <site name="Ps_L2_L3_IVD_Ps_L2_L3_IVD-P1_r" pos="0.00196252 0.00338519 0.0214479"/>
                <site name="Ps_L2_TP_Ps_L2_TP-P1_l" pos="-0.0216214 0.014587 -0.022249"/>
                <site name="Ps_L2_L3_IVD_Ps_L2_L3_IVD-P1_l" pos="0.00196252 0.00338519 -0.0214479"/>
                <site name="IL_L2_IL_L2-P2_r" pos="-0.0298319 0.0116685 0.0285294"/>
                <site name="IL_L2_IL_L2-P2_l" pos="-0.0298319 0.0116685 -0.0285294"/>
                <site name="IL_R5_IL_r5_R-P2_r" pos="-0.0496298 0.00211134 0.04157"/>
                <site name="IL_R6_IL_r6_R-P2_r" pos="-0.0492143 0.00236612 0.04436"/>
                <site name="IL_R7_IL_r7_R-P2_r" pos="-0.0486649 0.00237387 0.04726"/>
                <site name="IL_R8_IL_r8_R-P2_r" pos="-0.0481978 0.00285524 0.05001"/>
                <site name="IL_R9_IL_r9_R-P2_r" pos="-0.0483524 0.00265461 0.05219"/>
                <site name="IL_R10_IL_r10_R-P2_r" pos="-0.0480883 0.00262684 0.05467"/>
                <site name="IL_R11_IL_r11_R-P2_r" pos="-0.0479471 0.00270337 0.05769"/>
                <site name="IL_R5_IL_r5_R-P2_l" pos="-0.0496298 0.00211134 -0.04157"/>
                <site name="IL_R6_IL_r6_R-P2_l" pos="-0.0492143 0.00236612 -0.04436"/>
                <site name="IL_R7_IL_r7_R-P2_l" pos="-0.0486649 0.00237387 -0.04726"/>
                <site name="IL_R8_IL_r8_R-P2_l" pos="-0.0481978 0.00285524 -0.05001"/>
                <site name="IL_R9_IL_r9_R-P2_l" pos="-0.0483524 0.00265461 -0.05219"/>
                <site name="IL_R10_IL_r10_R-P2_l" pos="-0.0480883 0.00262684 -0.05467"/>
                <site name="IL_R11_IL_r11_R-P2_l" pos="-0.0479471 0.00270337 -0.05769"/>
                <site name="LTpT_T2_LTpT_t2_R-P1_r" pos="-0.0447961 -0.0143228 0.00383"/>
                <site name="LTpT_T5_LTpT_t5_R-P2_r" pos="-0.044 0.0044 0.0064"/>
                <site name="LTpT_T6_LTpT_t6_R-P2_r" pos="-0.044 0.0044 0.009"/>
                <site name="LTpT_T7_LTpT_t7_R-P2_r" pos="-0.04399 0.0044 0.011"/>
                <site name="LTpT_T8_LTpT_t8_R-P2_0_r" pos="-0.0453159 0.00310151 0.01094"/>
                <site name="LTpT_T9_LTpT_t9_R-P3_0_r" pos="-0.0447163 0.00347304 0.0115"/>
                <site name="LTpT_T10_LTpT_t10_R-P3_r" pos="-0.044 0.00338 0.01525"/>
                <site name="LTpT_T11_LTpT_t11_R-P2_0_r" pos="-0.046 0.00338 0.01983"/>
                <site name="LTpT_T12_LTpT_t12_R-P2_0_r" pos="-0.0458028 0.00398333 0.0225543"/>
                <site name="LTpT_R4_LTpT_r4_R-P2_r" pos="-0.0463322 0.00545622 0.01148"/>
                <site name="LTpT_R5_LTpT_r5_R-P2_r" pos="-0.0474338 0.00463268 0.0141962"/>
                <site name="LTpT_R6_LTpT_r6_R-P2_0_r" pos="-0.044 0.0044 0.014"/>
                <site name="LTpT_R7_LTpT_r7_R-P2_1_r" pos="-0.04399 0.00431532 0.0172724"/>
                <site name="LTpT_R8_LTpT_r8_R-P2_1_r" pos="-0.04399 0.00388 0.0205414"/>
                <site name="LTpT_R9_LTpT_r9_R-P2_1_r" pos="-0.0439905 0.00393671 0.0241884"/>
                <site name="LTpT_R10_LTpT_r10_R-P2_1_r" pos="-0.0439356 0.00364643 0.027333"/>
                <site name="LTpT_R11_LTpT_r11_R-P4_r" pos="-0.0440238 0.00448 0.0355734"/>
                <site name="LTpT_R12_LTpT_r12_R-P2_1_r" pos="-0.044 0.0044 0.0388153"/>
                <site name="LTpT_T2_LTpT_t2_R-P1_l" pos="-0.0447961 -0.0143228 -0.00383"/>
                <site name="LTpT_T5_LTpT_t5_R-P2_l" pos="-0.044 0.0044 -0.0064"/>
                <site name="LTpT_T6_LTpT_t6_R-P2_l" pos="-0.044 0.0044 -0.009"/>
                <site name="LTpT_T7_LTpT_t7_R-P2_l" pos="-0.04399 0.0044 -0.011"/>
                <site name="LTpT_T8_LTpT_t8_R-P2_0_l" pos="-0.0453159 0.00310151 -0.01094"/>
                <site name="LTpT_T9_LTpT_t9_R-P3_0_l" pos="-0.0447163 0.00347304 -0.0115"/>
                <site name="LTpT_T10_LTpT_t10_R-P3_l" pos="-0.044 0.00338 -0.01525"/>
                <site name="LTpT_T11_LTpT_t11_R-P2_0_l" pos="-0.046 0.00338 -0.01983"/>
                <site name="LTpT_T12_LTpT_t12_R-P2_0_l" pos="-0.0458028 0.00398333 0.0225543"/>
                <site name="LTpT_R4_LTpT_r4_R-P2_l" pos="-0.0463322 0.00545622 -0.01148"/>
                <site name="LTpT_R5_LTpT_r5_R-P2_l" pos="-0.0474338 0.00463268 -0.0141962"/>
                <site name="LTpT_R6_LTpT_r6_R-P2_0_l" pos="-0.044 0.0044 -0.014"/>
                <site name="LTpT_R7_LTpT_r7_R-P2_1_l" pos="-0.04399 0.00431532 -0.0172724"/>
                <site name="LTpT_R8_LTpT_r8_R-P2_1_l" pos="-0.04399 0.00388 -0.0205414"/>
                <site name="LTpT_R9_LTpT_r9_R-P2_1_l" pos="-0.0439905 0.00393671 -0.0241884"/>
                <site name="LTpT_R10_LTpT_r10_R-P2_1_l" pos="-0.0439356 0.00364643 -0.027333"/>
                <site name="LTpT_R11_LTpT_r11_R-P4_l" pos="-0.0440238 0.00448 -0.0355734"/>
                <site name="LTpT_R12_LTpT_r12_R-P2_1_l" pos="-0.044 0.0044 -0.0388153"/>
                <site name="LTpL_L2_pathpoint_0_r" pos="-0.0287627 0.0125583 0.0203"/>
                <site name="LTpL_L2_pathpoint_0_l" pos="-0.0287627 0.0125583 -0.0203"/>
                <site name="QL_post_I.2-L2_L2_TP-P2_r" pos="-0.031 0.012 0.0303"/>
                <site name="QL_post_I.3-L2_L2_TP-P2_r" pos="-0.031 0.012 0.0303"/>
                <site name="QL_post_I.2-L2_L2_TP-P2_l" pos="-0.031 0.012 -0.0303"/>
                <site name="QL_post_I.3-L2_L2_TP-P2_l" pos="-0.031 0.012 -0.0303"/>
                <site name="QL_mid_L2-12.1_QL_mid_L2-12.1-P1_0_r" pos="-0.0291214 0.0168959 0.02562"/>
                <site name="QL_mid_L2-12.1_QL_mid_L2-12.1-P1_0_l" pos="-0.0291214 0.0168959 -0.02562"/>
                <site name="MF_m2s_MF_m2s-P2_r" pos="-0.0358341 -0.0117591 0.00355"/>
                <site name="MF_m2t.1_MF_m2t.1-P2_r" pos="-0.03956 -0.01839 0.00364"/>
                <site name="MF_m2t.2_MF_m2t.2-P2_r" pos="-0.03956 -0.01839 0.00364"/>
                <site name="MF_m2t.3_MF_m2t.3-P2_r" pos="-0.038808 -0.0187383 0.00236534"/>
                <site name="MF_m2.laminar_MF_m2.laminar-P2_r" pos="-0.032901 -0.00561 0.00674"/>
                <site name="MF_m2s_MF_m2s-P2_l" pos="-0.0358341 -0.0117591 -0.00355"/>
                <site name="MF_m2t.1_MF_m2t.1-P2_l" pos="-0.03956 -0.01839 -0.00364"/>
                <site name="MF_m2t.2_MF_m2t.2-P2_l" pos="-0.03956 -0.01839 -0.00364"/>
                <site name="MF_m2t.3_MF_m2t.3-P2_l" pos="-0.038808 -0.0187383 -0.00236534"/>
                <site name="MF_m2.laminar_MF_m2.laminar-P2_l" pos="-0.032901 -0.00561 -0.00674"/>
                <body name="lumbar1" pos="-0.0114 0.0288 0">
                  <inertial pos="0.039 0.017 0" quat="0.707107 0 0 0.707107" mass="1.677" diaginertia="0.01753 0.01113 0.0064"/>
                  <site name="Ps_L1_VB_Ps_L1_VB-P1_r" pos="-0.0101595 0.02327 0.02"/>
                  <site name="Ps_L1_TP_Ps_L1_TP-P1_r" pos="-0.02325 0.0146584 0.0226252"/>
                  <site name="Ps_L1_L2_IVD_Ps_L1_L2_IVD-P1_r" pos="-0.00125362 0.00350798 0.0206834"/>
                  <site name="Ps_L1_VB_Ps_L1_VB-P1_l" pos="-0.0101595 0.02327 -0.02"/>
                  <site name="Ps_L1_TP_Ps_L1_TP-P1_l" pos="-0.02325 0.0146584 -0.0226252"/>
                  <site name="Ps_L1_L2_IVD_Ps_L1_L2_IVD-P1_l" pos="-0.00125362 0.00350798 -0.0206834"/>
                  <site name="IL_L1_IL_L1-P2_r" pos="-0.0300702 0.0155021 0.0291785"/>
                  <site name="IL_L1_IL_L1-P2_l" pos="-0.0300702 0.0155021 -0.0291785"/>
                  <site name="LTpT_T1_LTpT_t1_R-P1_r" pos="-0.0459749 -0.0105702 0.00321"/>
                  <site name="LTpT_T3_LTpT_t3_R-P2_r" pos="-0.03711 -0.01402 0.005"/>
                  <site name="LTpT_T4_LTpT_t4_R-P2_r" pos="-0.0371129 -0.0140247 0.00612"/>
                  <site name="LTpT_T1_LTpT_t1_R-P1_l" pos="-0.0459749 -0.0105702 -0.00321"/>
                  <site name="LTpT_T3_LTpT_t3_R-P2_l" pos="-0.03711 -0.01402 -0.005"/>
                  <site name="LTpT_T4_LTpT_t4_R-P2_l" pos="-0.0371129 -0.0140247 -0.00612"/>
                  <site name="LTpL_L1_pathpoint_0_r" pos="-0.0290759 0.0150555 0.0217951"/>
                  <site name="LTpL_L1_pathpoint_0_l" pos="-0.0290759 0.0150555 -0.0217951"/>
                  <site name="QL_post_I.3-L1_L1_TP-P1_r" pos="-0.0326362 0.0148767 0.029"/>
                  <site name="QL_post_I.3-L1_L1_TP-P1_l" pos="-0.0326362 0.0148767 -0.029"/>
                  <site name="MF_m1s_MF_m1s-P2_r" pos="-0.0343145 -0.0131463 0.00301684"/>
                  <site name="MF_m1t.1_MF_m1t.1-P2_r" pos="-0.0409385 -0.0160046 0.00309636"/>
                  <site name="MF_m1t.2_MF_m1t.2-P2_r" pos="-0.04094 -0.016 0.0031"/>
                  <site name="MF_m1t.3_MF_m1t.3-P2_r" pos="-0.04094 -0.016 0.0031"/>
                  <site name="MF_m1.laminar_MF_m1.laminar-P2_r" pos="-0.0341019 -0.00560525 0.00619"/>
                  <site name="MF_m1s_MF_m1s-P2_l" pos="-0.0343145 -0.0131463 -0.00301684"/>
                  <site name="MF_m1t.1_MF_m1t.1-P2_l" pos="-0.0409385 -0.0160046 -0.00309636"/>
                  <site name="MF_m1t.2_MF_m1t.2-P2_l" pos="-0.04094 -0.016 -0.0031"/>
                  <site name="MF_m1t.3_MF_m1t.3-P2_l" pos="-0.04094 -0.016 -0.0031"/>
                  <site name="MF_m1.laminar_MF_m1.laminar-P2_l" pos="-0.0341019 -0.00560525 -0.00619"/>
                  <body name="torso" pos="0.0025 -0.089 0">
                    <inertial pos="0.0046 0.246 0" mass="18.619" diaginertia="0.165 0.15 0.125"/>
                    <geom class="myotorso_coll" size="0.08 0.077" pos="0.036 -0.02 0" quat="0.707388 0 0 0.706825" mass="0"/>
                    <geom name="thorax_coll1" class="myotorso_coll" size="0.26 0.095 0.14" pos="0.016 0.16 0" quat="0.659983 0 0 0.75128" type="ellipsoid" mass="0"/>
                    <geom name="thorax_coll2" class="myotorso_coll" size="0.11 0.065" pos="0.011 0.25 0" quat="0.707388 0 0 0.706825" mass="0"/>
                    <geom name="thorax_coll3" class="myotorso_coll" size="0.075 0.145" pos="-0.009 0.335 0" quat="0.707388 0 0 0.706825" mass="0"/>
                    <geom name="back_cylinder_l" class="myotorso_back_wrap" size="0.166 0.13" pos="-0.21 0.04 0"/>
                    <geom name="Chest_ellipsoid_r" size="0.073" pos="0.008 0.21 0.01" quat="0.97517 -0.0198338 -0.197677 0.0978434" group="3" rgba="0.5 0.5 0.9 0.5"/>
                    <geom name="Chest_ellipsoid_l" size="0.073" pos="0.008 0.21 -0.01" quat="0.97517 0.0198338 0.197677 0.0978434" group="3" rgba="0.5 0.5 0.9 0.5"/>
                    <geom name="Cylinder_abdomen" class="myotorso_back_wrap" size="0.09 0.13" pos="0.225 0.1 0"/>
                    <site name="clavicle_l" class="myotorso_marker" pos="0.021 0.39 -0.058"/>
                    <site name="clavicle_r" class="myotorso_marker" pos="0.021 0.39 0.058"/>
                    <site name="clavicle_spine" class="myotorso_marker" pos="-0.01 0.4 0"/>
                    <site name="thoracis_spine" class="myotorso_marker" pos="-0.018 0.194 0"/>
                    <site name="chest" class="myotorso_marker" pos="0.084 0.221 0"/>
                    <site name="Abs_sidesite" class="myotorso_sidesite" pos="0.03 0.05 0"/>
                    <site name="Shoulder_l" size="0.0005" pos="-0.11 0.3 -0.07" rgba="0 1 0 1"/>
                    <site name="Shoulder_r" size="0.0005" pos="-0.11 0.3 0.07" rgba="0 1 0 1"/>
                    <site name="Chest_sidesite_r" class="myotorso_sidesite" pos="-0.02082 0.21 0.07816"/>
                    <site name="Chest_sidesite_l" class="myotorso_sidesite" pos="-0.02082 0.21 -0.07816"/>
                    <site name="rect_abd_rect_abd-P2_r" pos="0.08806 0.22257 -0.03445"/>
                    <site name="rect_abd_rect_abd-P2_l" pos="0.08806 0.22257 0.03445"/>
                    <site name="back_cylinder_l_IL_L2_1_sidesite_r" class="myotorso_sidesite" pos="-0.0403295 -0.0732604 -0.120523"/>
                    <site name="back_cylinder_l_IL_L3_1_sidesite_r" class="myotorso_sidesite" pos="-0.108976 0.217229 0.0537206"/>
                    <site name="back_cylinder_l_IL_L4_1_sidesite_r" class="myotorso_sidesite" pos="-0.0465512 0.162068 -0.10054"/>
                    <site name="back_cylinder_l_IL_L2_1_sidesite_l" class="myotorso_sidesite" pos="-0.0403295 -0.0732604 0.120523"/>
                    <site name="back_cylinder_l_IL_L3_1_sidesite_l" class="myotorso_sidesite" pos="-0.108976 0.217229 -0.0537206"/>
                    <site name="back_cylinder_l_IL_L4_1_sidesite_l" class="myotorso_sidesite" pos="-0.0465512 0.162068 0.10054"/>
                    <site name="IL_R5_IL_r5_R-P2_0_r" pos="-0.07928 0.175415 0.04327"/>
                    <site name="IL_R5_IL_r5_R-P3_r" pos="-0.0807876 0.202609 0.0434"/>
                    <site name="IL_R5_IL_r5_R-P4_r" pos="-0.082702 0.23174 0.04377"/>
                    <site name="IL_R5_IL_r5_R-P5_r" pos="-0.0835858 0.260188 0.04501"/>
                    <site name="IL_R5_IL_r5_R-P6_r" pos="-0.0808487 0.280829 0.0453"/>
                    <site name="IL_R5_IL_r5_R-P7_r" pos="-0.0761377 0.300764 0.04557"/>
                    <site name="IL_R6_IL_r6_R-P2_0_r" pos="-0.0800841 0.173627 0.04615"/>
                    <site name="IL_R6_IL_r6_R-P3_r" pos="-0.083302 0.205151 0.04643"/>
                    <site name="IL_R6_IL_r6_R-P4_r" pos="-0.0839592 0.235088 0.04728"/>
                    <site name="IL_R6_IL_r6_R-P5_r" pos="-0.0816046 0.262818 0.04827"/>
                    <site name="IL_R6_IL_r6_R-P6_r" pos="-0.0762123 0.276765 0.04859"/>
                    <site name="IL_R7_IL_r7_R-P2_0_r" pos="-0.0803486 0.174563 0.04866"/>
                    <site name="IL_R7_IL_r7_R-P3_r" pos="-0.0833554 0.203554 0.04918"/>
                    <site name="IL_R7_IL_r7_R-P4_r" pos="-0.084366 0.234157 0.04955"/>
                    <site name="IL_R7_IL_r7_R-P5_r" pos="-0.0792041 0.257745 0.0508997"/>
                    <site name="IL_R8_IL_r8_R-P2_0_r" pos="-0.0790523 0.170344 0.05123"/>
                    <site name="IL_R8_IL_r8_R-P3_r" pos="-0.0811061 0.203526 0.0510496"/>
                    <site name="IL_R8_IL_r8_R-P4_r" pos="-0.079718 0.227964 0.05229"/>
                    <site name="IL_R9_IL_r9_R-P2_0_r" pos="-0.0794897 0.174496 0.05371"/>
                    <site name="IL_R9_IL_r9_R-P3_r" pos="-0.07694 0.193965 0.05379"/>
                    <site name="IL_R10_IL_r10_R-P2_0_r" pos="-0.0749575 0.162842 0.05623"/>
                    <site name="IL_R11_IL_r11_R-P2_0_r" pos="-0.0624397 0.135882 0.0599"/>
                    <site name="IL_R12_IL_r12_R-P2_r" pos="-0.0383346 0.106097 0.0594"/>
                    <site name="IL_R5_IL_r5_R-P2_0_l" pos="-0.07928 0.175415 -0.04327"/>
                    <site name="IL_R5_IL_r5_R-P3_l" pos="-0.0807876 0.202609 -0.0434"/>
                    <site name="IL_R5_IL_r5_R-P4_l" pos="-0.082702 0.23174 -0.04377"/>
                    <site name="IL_R5_IL_r5_R-P5_l" pos="-0.0835858 0.260188 -0.04501"/>
                    <site name="IL_R5_IL_r5_R-P6_l" pos="-0.0808487 0.280829 -0.0453"/>
                    <site name="IL_R5_IL_r5_R-P7_l" pos="-0.0761377 0.300764 -0.04557"/>
                    <site name="IL_R6_IL_r6_R-P2_0_l" pos="-0.0800841 0.173627 -0.04615"/>
                    <site name="IL_R6_IL_r6_R-P3_l" pos="-0.083302 0.205151 -0.04643"/>
                    <site name="IL_R6_IL_r6_R-P4_l" pos="-0.0839592 0.235088 -0.04728"/>
                    <site name="IL_R6_IL_r6_R-P5_l" pos="-0.0816046 0.262818 -0.04827"/>
                    <site name="IL_R6_IL_r6_R-P6_l" pos="-0.0762123 0.276765 -0.04859"/>
                    <site name="IL_R7_IL_r7_R-P2_0_l" pos="-0.0803486 0.174563 -0.04866"/>
                    <site name="IL_R7_IL_r7_R-P3_l" pos="-0.0833554 0.203554 -0.04918"/>
                    <site name="IL_R7_IL_r7_R-P4_l" pos="-0.084366 0.234157 -0.04955"/>
                    <site name="IL_R7_IL_r7_R-P5_l" pos="-0.0792041 0.257745 -0.0509"/>
                    <site name="IL_R8_IL_r8_R-P2_0_l" pos="-0.0790523 0.170344 -0.05123"/>
                    <site name="IL_R8_IL_r8_R-P3_l" pos="-0.0811061 0.203526 -0.05105"/>
                    <site name="IL_R8_IL_r8_R-P4_l" pos="-0.079718 0.227964 -0.05229"/>
                    <site name="IL_R9_IL_r9_R-P2_0_l" pos="-0.0794897 0.174496 -0.05371"/>
                    <site name="IL_R9_IL_r9_R-P3_l" pos="-0.07694 0.193965 -0.05379"/>
                    <site name="IL_R10_IL_r10_R-P2_0_l" pos="-0.0749575 0.162842 -0.05623"/>
                    <site name="IL_R11_IL_r11_R-P2_0_l" pos="-0.0624397 0.135882 -0.0599"/>
                    <site name="IL_R12_IL_r12_R-P2_l" pos="-0.0383346 0.106097 -0.0594"/>
                    <site name="LTpT_T1_LTpT_t1_R-P2_r" pos="-0.0523817 0.399196 0.02615"/>
                    <site name="Chest_ellipsoid_LTpT_T1_1_sidesite_r" class="myotorso_sidesite" pos="-0.06459 0.2237 0.01425"/>
                    <site name="LTpT_T2_LTpT_t2_R-P2_r" pos="-0.0561283 0.380255 0.02654"/>
                    <site name="Chest_ellipsoid_LTpT_T2_1_sidesite_r" class="myotorso_sidesite" pos="-0.06459 0.2237 0.01425"/>
                    <site name="LTpT_T3_LTpT_t3_R-P2_0_r" pos="-0.0651001 0.358859 0.02598"/>
                    <site name="Chest_ellipsoid_LTpT_T3_2_sidesite_r" class="myotorso_sidesite" pos="-0.06459 0.2237 0.01425"/>
                    <site name="LTpT_T4_LTpT_t4_R-P2_0_r" pos="-0.0732536 0.337677 0.02615"/>
                    <site name="Chest_ellipsoid_LTpT_T4_2_sidesite_r" class="myotorso_sidesite" pos="-0.06459 0.2237 0.01425"/>
                    <site name="LTpT_T5_LTpT_t5_R-P2_0_r" pos="-0.0761378 0.314622 0.02808"/>
                    <site name="Chest_ellipsoid_LTpT_T5_2_sidesite_r" class="myotorso_sidesite" pos="-0.06459 0.2237 0.01425"/>
                    <site name="LTpT_T6_LTpT_t6_R-P3_r" pos="-0.0747978 0.186286 0.01547"/>
                    <site name="LTpT_T6_LTpT_t6_R-P2_0_r" pos="-0.08338 0.289296 0.02766"/>
                    <site name="LTpT_T7_LTpT_t7_R-P3_r" pos="-0.0759558 0.18626 0.01956"/>
                    <site name="LTpT_T7_LTpT_t7_R-P2_0_r" pos="-0.0822431 0.263091 0.02647"/>
                    <site name="LTpT_T8_LTpT_t8_R-P2_1_r" pos="-0.0804592 0.235899 0.0255"/>
                    <site name="LTpT_T9_LTpT_t9_R-P2_0_r" pos="-0.07694 0.218354 0.02633"/>
                    <site name="LTpT_T10_LTpT_t10_R-P2_1_r" pos="-0.0698233 0.189776 0.0181"/>
                    <site name="LTpT_T11_LTpT_t11_R-P2_1_r" pos="-0.060879 0.161718 0.01762"/>
                    <site name="LTpT_T12_LTpT_t12_R-P2_1_r" pos="-0.052717 0.13133 0.01818"/>
                    <site name="LTpT_R4_LTpT_r4_R-P2_0_r" pos="-0.0768261 0.18568 0.026"/>
                    <site name="LTpT_R4_LTpT_r4_R-P3_r" pos="-0.0775768 0.21098 0.02858"/>
                    <site name="LTpT_R4_LTpT_r4_R-P4_r" pos="-0.0782966 0.237256 0.0311206"/>
                    <site name="LTpT_R4_LTpT_r4_R-P5_r" pos="-0.0768087 0.264526 0.0335195"/>
                    <site name="LTpT_R4_LTpT_r4_R-P6_r" pos="-0.0755378 0.329822 0.03839"/>
                    <site name="LTpT_R5_LTpT_r5_R-P2_0_r" pos="-0.0798949 0.184355 0.02991"/>
                    <site name="LTpT_R5_LTpT_r5_R-P3_r" pos="-0.0792869 0.209431 0.03197"/>
                    <site name="LTpT_R5_LTpT_r5_R-P4_r" pos="-0.0800066 0.236893 0.03464"/>
                    <site name="LTpT_R5_LTpT_r5_R-P5_r" pos="-0.0777671 0.26326 0.03652"/>
                    <site name="LTpT_R5_LTpT_r5_R-P6_r" pos="-0.0748222 0.303827 0.03919"/>
                    <site name="LTpT_R6_LTpT_r6_R-P2_1_r" pos="-0.0798949 0.182502 0.03101"/>
                    <site name="LTpT_R6_LTpT_r6_R-P3_r" pos="-0.0803073 0.209123 0.0346608"/>
                    <site name="LTpT_R6_LTpT_r6_R-P4_r" pos="-0.080858 0.236432 0.03735"/>
                    <site name="LTpT_R6_LTpT_r6_R-P5_r" pos="-0.0774916 0.263171 0.0395202"/>
                    <site name="LTpT_R6_LTpT_r6_R-P6_r" pos="-0.07361 0.282893 0.0401"/>
                    <site name="LTpT_R7_LTpT_r7_R-P2_2_r" pos="-0.0803487 0.181455 0.0354903"/>
                    <site name="LTpT_R7_LTpT_r7_R-P3_r" pos="-0.0808579 0.207772 0.03959"/>
                    <site name="LTpT_R7_LTpT_r7_R-P4_r" pos="-0.0818684 0.235973 0.04225"/>
                    <site name="LTpT_R7_LTpT_r7_R-P5_r" pos="-0.0792041 0.259426 0.04333"/>
                    <site name="LTpT_R8_LTpT_r8_R-P2_2_r" pos="-0.0812671 0.180838 0.04071"/>
                    <site name="LTpT_R8_LTpT_r8_R-P3_r" pos="-0.0811062 0.206371 0.04372"/>
                    <site name="LTpT_R8_LTpT_r8_R-P4_r" pos="-0.079718 0.230529 0.04635"/>
                    <site name="LTpT_R9_LTpT_r9_R-P2_2_r" pos="-0.0807942 0.178822 0.04336"/>
                    <site name="LTpT_R9_LTpT_r9_R-P3_r" pos="-0.0802242 0.200367 0.0467599"/>
                    <site name="LTpT_R10_LTpT_r10_R-P2_2_r" pos="-0.0791894 0.172879 0.04689"/>
                    <site name="LTpT_R11_LTpT_r11_R-P2_0_r" pos="-0.0650216 0.147656 0.04556"/>
                    <site name="LTpT_R12_LTpT_r12_R-P2_2_r" pos="-0.0450351 0.121644 0.04661"/>
                    <site name="LTpT_T1_LTpT_t1_R-P2_l" pos="-0.0523817 0.399196 -0.02615"/>
                    <site name="Chest_ellipsoid_LTpT_T1_1_sidesite_l" class="myotorso_sidesite" pos="-0.06459 0.2237 -0.01425"/>
                    <site name="LTpT_T2_LTpT_t2_R-P2_l" pos="-0.0561283 0.380255 -0.02654"/>
                    <site name="Chest_ellipsoid_LTpT_T2_1_sidesite_l" class="myotorso_sidesite" pos="-0.06459 0.2237 -0.01425"/>
                    <site name="LTpT_T3_LTpT_t3_R-P2_0_l" pos="-0.0651001 0.358859 -0.02598"/>
                    <site name="Chest_ellipsoid_LTpT_T3_2_sidesite_l" class="myotorso_sidesite" pos="-0.06459 0.2237 -0.01425"/>
                    <site name="LTpT_T4_LTpT_t4_R-P2_0_l" pos="-0.0732536 0.337677 -0.02615"/>
                    <site name="Chest_ellipsoid_LTpT_T4_2_sidesite_l" class="myotorso_sidesite" pos="-0.06459 0.2237 -0.01425"/>
                    <site name="LTpT_T5_LTpT_t5_R-P2_0_l" pos="-0.0761378 0.314622 -0.02808"/>
                    <site name="Chest_ellipsoid_LTpT_T5_2_sidesite_l" class="myotorso_sidesite" pos="-0.06459 0.2237 -0.01425"/>
                    <site name="LTpT_T6_LTpT_t6_R-P3_l" pos="-0.0747978 0.186286 -0.01547"/>
                    <site name="LTpT_T6_LTpT_t6_R-P2_0_l" pos="-0.08338 0.289296 -0.02766"/>
                    <site name="LTpT_T7_LTpT_t7_R-P3_l" pos="-0.0759558 0.18626 -0.01956"/>
                    <site name="LTpT_T7_LTpT_t7_R-P2_0_l" pos="-0.0822431 0.263091 -0.02647"/>
                    <site name="LTpT_T8_LTpT_t8_R-P2_1_l" pos="-0.0804592 0.235899 -0.0255"/>
                    <site name="LTpT_T9_LTpT_t9_R-P2_0_l" pos="-0.07694 0.218354 -0.02633"/>
                    <site name="LTpT_T10_LTpT_t10_R-P2_1_l" pos="-0.0698233 0.189776 -0.0181"/>
                    <site name="LTpT_T11_LTpT_t11_R-P2_1_l" pos="-0.060879 0.161718 -0.01762"/>
                    <site name="LTpT_T12_LTpT_t12_R-P2_1_l" pos="-0.052717 0.13133 0.01818"/>
                    <site name="LTpT_R4_LTpT_r4_R-P2_0_l" pos="-0.0768261 0.18568 -0.026"/>
                    <site name="LTpT_R4_LTpT_r4_R-P3_l" pos="-0.0775768 0.21098 -0.02858"/>
                    <site name="LTpT_R4_LTpT_r4_R-P4_l" pos="-0.0782966 0.237256 -0.03112"/>
                    <site name="LTpT_R4_LTpT_r4_R-P5_l" pos="-0.0768087 0.264526 -0.03352"/>
                    <site name="LTpT_R4_LTpT_r4_R-P6_l" pos="-0.0755378 0.329822 -0.03839"/>
                    <site name="LTpT_R5_LTpT_r5_R-P2_0_l" pos="-0.0798949 0.184355 -0.02991"/>
                    <site name="LTpT_R5_LTpT_r5_R-P3_l" pos="-0.0792869 0.209431 -0.03197"/>
                    <site name="LTpT_R5_LTpT_r5_R-P4_l" pos="-0.0800066 0.236893 -0.03464"/>
                    <site name="LTpT_R5_LTpT_r5_R-P5_l" pos="-0.0777671 0.26326 -0.03652"/>
                    <site name="LTpT_R5_LTpT_r5_R-P6_l" pos="-0.0748222 0.303827 -0.03919"/>
                    <site name="LTpT_R6_LTpT_r6_R-P2_1_l" pos="-0.0798949 0.182502 -0.03101"/>
                    <site name="LTpT_R6_LTpT_r6_R-P3_l" pos="-0.0803073 0.209123 -0.03466"/>
                    <site name="LTpT_R6_LTpT_r6_R-P4_l" pos="-0.080858 0.236432 -0.03735"/>
                    <site name="LTpT_R6_LTpT_r6_R-P5_l" pos="-0.0774916 0.263171 -0.03952"/>
                    <site name="LTpT_R6_LTpT_r6_R-P6_l" pos="-0.07361 0.282893 -0.0401"/>
                    <site name="LTpT_R7_LTpT_r7_R-P2_2_l" pos="-0.0803487 0.181455 -0.03549"/>
                    <site name="LTpT_R7_LTpT_r7_R-P3_l" pos="-0.0808579 0.207772 -0.03959"/>
                    <site name="LTpT_R7_LTpT_r7_R-P4_l" pos="-0.0818684 0.235973 -0.04225"/>
                    <site name="LTpT_R7_LTpT_r7_R-P5_l" pos="-0.0792041 0.259426 -0.04333"/>
                    <site name="LTpT_R8_LTpT_r8_R-P2_2_l" pos="-0.0812671 0.180838 -0.04071"/>
                    <site name="LTpT_R8_LTpT_r8_R-P3_l" pos="-0.0811062 0.206371 -0.04372"/>
                    <site name="LTpT_R8_LTpT_r8_R-P4_l" pos="-0.079718 0.230529 -0.04635"/>
                    <site name="LTpT_R9_LTpT_r9_R-P2_2_l" pos="-0.0807942 0.178822 -0.04336"/>
                    <site name="LTpT_R9_LTpT_r9_R-P3_l" pos="-0.0802242 0.200367 -0.04676"/>
                    <site name="LTpT_R10_LTpT_r10_R-P2_2_l" pos="-0.0791894 0.172879 -0.04689"/>
                    <site name="LTpT_R11_LTpT_r11_R-P2_0_l" pos="-0.0650216 0.147656 -0.04556"/>
                    <site name="LTpT_R12_LTpT_r12_R-P2_2_l" pos="-0.0450351 0.121644 -0.04661"/>
                    <site name="QL_mid_L3-12.3_quadratus_lumb_mid_L3_1-P1_r" pos="-0.0419115 0.11237 0.05166"/>
                    <site name="QL_mid_L3-12.2_quadratus_lumb_mid_L3_2-P2_r" pos="-0.0424782 0.119222 0.04319"/>
                    <site name="QL_mid_L3-12.1_quadratus_lumb_mid_L3_3-P2_r" pos="-0.0412845 0.1282 0.03119"/>
                    <site name="QL_mid_L2-12.1_QL_mid_L2-12.1-P1_r" pos="-0.04128 0.1282 0.03119"/>
                    <site name="QL_mid_L4-12.3_quadratus_lumb_mid_L4_1-P1_r" pos="-0.0417825 0.112316 0.05167"/>
                    <site name="QL_mid_L3-12.3_quadratus_lumb_mid_L3_1-P1_l" pos="-0.0419115 0.11237 -0.05166"/>
                    <site name="QL_mid_L3-12.2_quadratus_lumb_mid_L3_2-P2_l" pos="-0.0424782 0.119222 -0.04319"/>
                    <site name="QL_mid_L3-12.1_quadratus_lumb_mid_L3_3-P2_l" pos="-0.0412845 0.1282 -0.03119"/>
                    <site name="QL_mid_L2-12.1_QL_mid_L2-12.1-P1_l" pos="-0.04128 0.1282 -0.03119"/>
                    <site name="QL_mid_L4-12.3_quadratus_lumb_mid_L4_1-P1_l" pos="-0.0417825 0.112316 -0.05167"/>
                    <site name="QL_ant_I.2-T12_T12-P2_r" pos="-0.0142008 0.13014 0.01737"/>
                    <site name="QL_ant_I.3-T12_T12-P2_r" pos="-0.0142008 0.13014 0.01737"/>
                    <site name="QL_ant_I.2-12.1_12.1-P3_r" pos="-0.0402807 0.124401 0.03745"/>
                    <site name="QL_ant_I.3-12.1_12.1-P2_r" pos="-0.0402807 0.124401 0.03745"/>
                    <site name="QL_ant_I.3-12.2_12.2-P2_r" pos="-0.04024 0.11786 0.04608"/>
                    <site name="QL_ant_I.3-12.3_12.3-P3_r" pos="-0.03801 0.111359 0.05452"/>
                    <site name="QL_ant_I.2-T12_T12-P2_l" pos="-0.0142008 0.13014 -0.01737"/>
                    <site name="QL_ant_I.3-T12_T12-P2_l" pos="-0.0142008 0.13014 -0.01737"/>
                    <site name="QL_ant_I.2-12.1_12.1-P3_l" pos="-0.0402807 0.124401 -0.03745"/>
                    <site name="QL_ant_I.3-12.1_12.1-P2_l" pos="-0.0402807 0.124401 -0.03745"/>
                    <site name="QL_ant_I.3-12.2_12.2-P2_l" pos="-0.04024 0.11786 -0.04608"/>
                    <site name="QL_ant_I.3-12.3_12.3-P3_l" pos="-0.03801 0.111359 -0.05452"/>
                    <site name="EO1_EO1-P2_r" pos="0.0882 0.177994 0.09566"/>
                    <site name="EO2_EO2-P1_r" pos="0.0905898 0.14533 0.10478"/>
                    <site name="EO3_EO3-P1_r" pos="0.0853701 0.113322 0.10823"/>
                    <site name="EO4_EO4-P1_r" pos="0.0745605 0.0914164 0.10411"/>
                    <site name="EO5_EO5-P1_r" pos="0.0168281 0.107959 0.11786"/>
                    <site name="EO6_EO6-P1_r" pos="-0.00233202 0.0921232 0.10511"/>
                    <site name="IO4_IO4-P1_r" pos="0.0769886 0.110032 0.1145"/>
                    <site name="IO5_IO5-P1_r" pos="0.03742 0.09485 0.11111"/>
                    <site name="IO6_IO6-P1_r" pos="0.00544396 0.0844179 0.1"/>
                    <site name="EO1_EO1-P2_l" pos="0.0882 0.177994 -0.09566"/>
                    <site name="EO2_EO2-P1_l" pos="0.0905898 0.14533 -0.10478"/>
                    <site name="EO3_EO3-P1_l" pos="0.0853701 0.113322 -0.10823"/>
                    <site name="EO4_EO4-P1_l" pos="0.0745605 0.0914164 -0.10411"/>
                    <site name="EO5_EO5-P1_l" pos="0.0168281 0.107959 -0.11786"/>
                    <site name="EO6_EO6-P1_l" pos="-0.00233202 0.0921232 -0.10511"/>
                    <site name="IO4_IO4-P1_l" pos="0.0769886 0.110032 -0.1145"/>
                    <site name="IO5_IO5-P1_l" pos="0.03742 0.09485 -0.11111"/>
                    <site name="IO6_IO6-P1_l" pos="0.00544396 0.0844179 -0.1"/>
                    <body name="head_attach" pos="-0.005 -0.01 0">
                      <inertial pos="-0.005 -0.01 0" mass="0" diaginertia="0 0 0"/>
                      <body name="neck" childclass="myohead">
                        <inertial pos="-0.0170413 0.458011 0.000143403" quat="0.521029 0.44728 -0.546907 0.478918" mass="0.251148" diaginertia="0.000201537 0.000199957 5.38669e-05"/>
                        <geom name="hat_cervical_coll" class="myohead_coll" size="0.05 0.04" pos="-0.02 0.45 0" quat="0.703854 0.703294 -0.070621 -0.0705648" mass="0"/>
                        <body name="head" pos="0 0.5 0">
                          <inertial pos="0.0066231 0.0692721 1.39797e-05" quat="0.279916 0.649001 -0.27888 0.650132" mass="2.12632" diaginertia="0.00638303 0.00599184 0.00449355"/>
                          <geom name="hat_jaw_coll2" class="myohead_coll" size="0.07 0.12 0.065" pos="0.025 0.045 0" quat="0.939373 0 0 0.342898" type="ellipsoid" mass="0"/>
                          <geom name="hat_skull_coll" class="myohead_coll" size="0.1 0.1 0.075" pos="0 0.075 0" type="ellipsoid" mass="0"/>
                        </body>
                      </body>
                    </body>
                    <body name="Arm_attachment" pos="0.02 0.37 0" quat="0.5 -0.5 0.5 0.5">
                      <inertial pos="0.02 0.37 0" quat="0.5 -0.5 0.5 0.5" mass="0" diaginertia="0 0 0"/>
                      <body name="chest_r" quat="0.5 0.5 -0.5 -0.5">
                        <inertial pos="0 0 0" mass="0.001" diaginertia="1e-06 1e-06 1e-06"/>
                        <geom name="Thorax_ellipsoid" class="myotorso_wrap" size="0.08" pos="-0.0386 -0.1273 0.0709" quat="0.98192 0.00567093 -0.166487 0.0899079" mass="0"/>
                        <geom name="thorax_ellipsoid_l" class="myotorso_wrap" size="0.08" pos="-0.0386 -0.1273 -0.0709" quat="0.98192 -0.00567093 0.166487 0.0899079" mass="0"/>
                        <geom name="Thorax_ellipsoid_PECM2" class="myotorso_wrap" size="0.08" pos="-0.0386 -0.1273 0.0709" quat="0.98192 0.00567093 -0.166487 0.0899079" rgba="1 0 0 0" mass="0"/>
                        <geom name="thorax_ellipsoid_PECM2_l" class="myotorso_wrap" size="0.08" pos="-0.0386 -0.1273 -0.0709" quat="0.98192 -0.00567093 0.166487 0.0899079" rgba="1 0 0 0" mass="0"/>
                        <geom name="Thorax_ellipsoid_PECM3" class="myotorso_wrap" size="0.08" pos="-0.0386 -0.1273 0.0709" quat="0.98192 0.00567093 -0.166487 0.0899079" rgba="1 0 0 0" mass="0"/>
                        <geom name="thorax_ellipsoid_PECM3_l" class="myotorso_wrap" size="0.08" pos="-0.0386 -0.1273 -0.0709" quat="0.98192 -0.00567093 0.166487 0.0899079" rgba="1 0 0 0" mass="0"/>
                        <site name="PECM2_PECM2-P3_r" pos="0.03091 -0.03922 0.09705"/>
                        <site name="PECM2_PECM2-P3_l" pos="0.03091 -0.03922 -0.09705"/>
                        <site name="PECM2_PECM2-P4_r" pos="0.02769 -0.04498 0.02271"/>
                        <site name="PECM2_PECM2-P4_l" pos="0.02769 -0.04498 -0.02271"/>
                        <site name="Thorax_ellipsoid_PECM2_3_sidesite_r" pos="0.7614 0.6727 0.8709"/>
                        <site name="Thorax_ellipsoid_PECM2_3_sidesite_l" pos="0.7614 0.6727 -0.8709"/>
                        <site name="PECM3_PECM3-P3_r" pos="0.0525 -0.08417 0.08935"/>
                        <site name="PECM3_PECM3-P3_l" pos="0.0525 -0.08417 -0.08935"/>
                        <site name="PECM3_PECM3-P4_r" pos="0.05724 -0.11654 0.03787"/>
                        <site name="PECM3_PECM3-P4_l" pos="0.05724 -0.11654 -0.03787"/>
                        <site name="Thorax_ellipsoid_PECM3_3_sidesite_r" pos="0.7614 0.6727 0.8709"/>
                        <site name="Thorax_ellipsoid_PECM3_3_sidesite_l" pos="0.7614 0.6727 -0.8709"/>
                        <site name="LAT1_LAT1-P4_r" pos="-0.118595 -0.0799284 0.0681571"/>
                        <site name="LAT1_LAT1-P4_l" pos="-0.118595 -0.0799284 -0.0681571"/>
                        <site name="LAT1_LAT1-P5_r" pos="-0.11828 -0.10118 0.03316"/>
                        <site name="LAT1_LAT1-P5_l" pos="-0.11828 -0.10118 -0.03316"/>
                        <site name="LAT1_LAT1-P6_r" pos="-0.09578 -0.11724 0.00882"/>
                        <site name="LAT1_LAT1-P6_l" pos="-0.09578 -0.11724 -0.00882"/>
                        <site name="LAT2_LAT2-P4_r" pos="-0.123719 -0.12417 0.077034"/>
                        <site name="LAT2_LAT2-P4_l" pos="-0.123719 -0.12417 -0.077034"/>
                        <site name="LAT2_LAT2-P5_r" pos="-0.10992 -0.16908 0.02878"/>
                        <site name="LAT2_LAT2-P5_l" pos="-0.10992 -0.16908 -0.02878"/>
                        <site name="LAT2_LAT2-P6_r" pos="-0.07186 -0.18818 0.00815"/>
                        <site name="LAT2_LAT2-P6_l" pos="-0.07186 -0.18818 -0.00815"/>
                        <site name="LAT3_LAT3-P4_r" pos="-0.120427 -0.159545 0.0927434"/>
                        <site name="LAT3_LAT3-P4_l" pos="-0.120427 -0.159545 -0.0927434"/>
                        <site name="LAT3_LAT3-P5_r" pos="-0.11157 -0.19387 0.05532"/>
                        <site name="LAT3_LAT3-P5_l" pos="-0.11157 -0.19387 -0.05532"/>
                        <site name="LAT3_LAT3-P6_r" pos="-0.07117 -0.24858 0.00907"/>
                        <site name="LAT3_LAT3-P6_l" pos="-0.07117 -0.24858 -0.00907"/>
                        <site name="C7_marker_r" class="myotorso_marker" pos="-0.05613 0.05528 -0.00151"/>
                        <site name="C7_marker_l" class="myotorso_marker" pos="-0.05613 0.05528 0.00151"/>
                        <site name="TMAJ_LAT_PEC_CORBhh_sphere_PECM2_2_sidesite_r" pos="0.0510248 -0.016092 -0.0573453" rgba="1 0 0 0"/>
                        <site name="TMAJ_LAT_PEC_CORBhh_sphere_PECM2_2_sidesite_l" pos="0.0510248 -0.016092 0.0573453" rgba="1 0 0 0"/>
                        <body name="cervical_spine" pos="-0.03634 0.025 0">
                          <inertial pos="-0.03634 0.025 0" mass="0" diaginertia="0 0 0"/>
                          <site name="arm_attach_r" size="0.01" pos="0.044675 -0.01807 0.025465"/>
                          <site name="arm_attach_l" size="0.01" pos="0.044675 -0.01807 -0.025465"/>
                          <frame pos="0.044675 -0.01807 0.025465">
                            <body name="myoarm_r_root" childclass="main">
                              <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                              <site name="arm_root_attach_r" size="0.01"/>
                              <body name="clavicle_r" childclass="myoarm">
                                <inertial pos="-0.011096 0.0063723 0.054168" quat="0.906292 0.0334036 0.164622 -0.387838" mass="0.156" diaginertia="0.001 0.001 0.001"/>
                                <joint name="sternoclavicular_r2_r" range="-0.75 0" axis="0.0153 0.989299 -0.1451"/>
                                <joint name="sternoclavicular_r3_r" range="0 0.318" axis="-0.994473 0 -0.104997"/>
                                <site name="DELT1_DELT1-P4_r" pos="-0.014 0.01106 0.08021"/>
                                <site name="PECM1_PECM1-P3_r" pos="0.0264476 0.004005 0.057232"/>
                                <site name="PECM1_PECM1-P4_r" pos="0.00321 -0.00013 0.05113"/>
                                <site name="Clavicle_marker_r" class="myoarm_marker" pos="0.01835 -0.00464 -0.00046"/>
                                <body name="clavphant_r" pos="-0.01433 0.02007 0.1355">
                                  <inertial pos="0 0 0" mass="0.001" diaginertia="1 1 1"/>
                                  <joint name="unrotscap_r3_r" range="-0.318 0" axis="-0.994473 0 -0.104997"/>
                                  <joint name="unrotscap_r2_r" range="0 0.75" axis="0.0153 0.989299 -0.1451"/>
                                  <body name="scapula_r">
                                    <inertial pos="-0.054694 -0.035032 -0.043734" quat="0.453021 0.77921 0.0744129 0.426692" mass="0.70396" diaginertia="0.00199576 0.00103993 0.001"/>
                                    <joint name="acromioclavicular_r2_r" range="-0.152 0" axis="0.157095 0.947269 -0.279291"/>
                                    <joint name="acromioclavicular_r3_r" range="0 1.228" axis="-0.754084 0.297594 0.585487"/>
                                    <joint name="acromioclavicular_r1_r" range="0 0.552" axis="0.6377 0.1186 0.7611"/>
                                    <geom name="Deltoid2_ellipsoid" class="myoarm_wrap" size="0.033" pos="-0.0058 -0.0378 0.0096" quat="-0.423842 0.568442 0.433325 -0.556293"/>
                                    <geom name="Delt3_torus" class="myoarm_wrap" size="0.04" pos="-0.0973 -0.0428 -0.037" quat="0.916494 0.246518 0.233162 -0.211903"/>
                                    <geom name="INFSP_torus" class="myoarm_wrap" size="0.008" pos="-0.0561 -0.0199 -0.0112" quat="0.953924 0.0340622 0.288198 0.0762223"/>
                                    <geom name="TMIN_ellipsoid" class="myoarm_wrap" size="0.03" pos="-0.0418 -0.0519 -0.0359" quat="0.407504 -0.492108 -0.706779 -0.3037"/>
                                    <geom name="TRIlongglen_cylinder" class="myoarm_wrap" size="0.003 0.015" pos="-0.0359 -0.0309 -0.0132" quat="0.351544 0.110456 -0.628265 0.685201" type="cylinder"/>
                                    <geom name="Deltoid2_ellipsoid_DELT2" class="myoarm_wrap" size="0.0297339" pos="-0.0122268 -0.0345692 0.0127541" quat="-0.423842 0.568442 0.433325 -0.556293"/>
                                    <site name="Deltoid2_sidesite_r" pos="-0.006523 -0.02881 0.04238"/>
                                    <site name="Delt3_sidesite_r" pos="-0.0973 -0.0428 -0.037"/>
                                    <site name="INFSP_sidesite_r" pos="-0.0561 -0.0199 -0.0112"/>
                                    <site name="TMIN_sidesite_r" pos="-0.0475 -0.03803 -0.008771"/>
                                    <site name="TRIlongglen_sidesite_r" pos="-0.03881 -0.02953 -0.01083"/>
                                    <site name="s_glenohum_s_glenohum-P2_r" pos="-0.016 -0.023 -0.017"/>
                                    <site name="m_glenohum_m_glenohum-P2_r" pos="-0.014 -0.03 -0.019"/>
                                    <site name="i_glenohum_i_glenohum-P2_r" pos="-0.02 -0.036 -0.02"/>
                                    <site name="coracohum_coracohum-P2_r" pos="-0.006 -0.026 -0.025"/>
                                    <site name="DELT1_DELT1-P3_r" pos="0.04347 -0.03202 0.00499"/>
                                    <site name="DELT2_DELT2-P3_r" pos="5e-05 0.00294 0.02233"/>
                                    <site name="DELT2_DELT2-P4_r" pos="-0.01078 -0.00034 0.0062"/>
                                    <site name="Deltoid2_ellipsoid_DELT2_2_sidesite_r" pos="-0.0403233 -0.0328863 0.017157"/>
                                    <site name="DELT3_DELT3-P1_r" pos="-0.05573 0.00122 -0.02512"/>
                                    <site name="DELT3_DELT3-P2_r" pos="-0.07247 -0.03285 0.01233"/>
                                    <site name="Delt3_torus_DELT3_1_sidesite_r" pos="0.3027 0.3572 0.363"/>
                                    <site name="SUPSP_SUPSP-P2_r" pos="-0.00712933 0.0061517 0.011582"/>
                                    <site name="SUPSP_SUPSP-P3_r" pos="-0.044 -0.01512 -0.05855"/>
                                    <site name="INFSP_INFSP-P2_r" pos="-0.0477596 -0.0399154 -0.00963954"/>
                                    <site name="INFSP_INFSP-P3_r" pos="-0.07382 -0.05476 -0.04781"/>
                                    <site name="SUBSC_SUBSC-P2_r" pos="-0.01831 -0.05223 -0.02457"/>
                                    <site name="SUBSC_SUBSC-P3_r" pos="-0.07246 -0.03943 -0.06475"/>
                                    <site name="TMIN_TMIN-P2_r" pos="-0.09473 -0.07991 -0.04737"/>
                                    <site name="TMIN_TMIN-P3_r" pos="-0.09643 -0.08121 -0.05298"/>
                                    <site name="TMAJ_TMAJ-P3_r" pos="-0.09541 -0.109088 -0.0504081"/>
                                    <site name="TMAJ_TMAJ-P4_r" pos="-0.106617 -0.11056 -0.0757051"/>
                                    <site name="LAT1_LAT1-P3_r" pos="-0.0812616 -0.0723763 -0.0276194"/>
                                    <site name="LAT2_LAT2-P3_r" pos="-0.0886248 -0.0793882 -0.0268122"/>
                                    <site name="LAT3_LAT3-P3_r" pos="-0.0905824 -0.107059 -0.034711"/>
                                    <site name="CORB_CORB-P1_r" pos="0.0125 -0.04127 -0.02652"/>
                                    <site name="CORB_CORB-P2_r" pos="0.00483 -0.06958 -0.01563"/>
                                    <site name="TRIlong_TRIlong-P1_r" pos="-0.04565 -0.04073 -0.01377"/>
                                    <site name="BIClong_BIClong-P1_r" pos="-0.03123 -0.02353 -0.01305"/>
                                    <site name="BIClong_BIClong-P2_r" pos="-0.02094 -0.01309 -0.00461"/>
                                    <site name="BICshort_BICshort-P1_r" pos="0.01268 -0.03931 -0.02625"/>
                                    <site name="BICshort_BICshort-P2_r" pos="0.00093 -0.06704 -0.01593"/>
                                    <site name="Shoulder_marker_r" class="myoarm_marker" pos="0.0014 -0.00147 0.01369"/>
                                    <body name="scapphant_r" pos="-0.00955 -0.034 0.009">
                                      <inertial pos="0 0 0" mass="0.001" diaginertia="1 1 1"/>
                                      <joint name="unrothum_r1_r" range="-0.552 0" axis="0.6377 0.1186 0.7611"/>
                                      <joint name="unrothum_r3_r" range="-1.228 0" axis="-0.754084 0.297594 0.585487"/>
                                      <joint name="unrothum_r2_r" range="0 0.152" axis="0.157095 0.947269 -0.279291"/>
                                      <body name="humphant_r">
                                        <inertial pos="0 0 0" mass="0.001" diaginertia="1 1 1"/>
                                        <joint name="elv_angle_r" range="-1.658 2.269" axis="0.00479995 0.999089 0.0423995"/>
                                        <body name="humphant1_r">
                                          <inertial pos="0 0 0" mass="0.001" diaginertia="1 1 1"/>
                                          <joint name="shoulder_elv_r" range="0 3.142" axis="-0.998261 0.00229991 0.0588977"/>
                                          <joint name="shoulder1_r2_r" range="-2.242 1.658" axis="0.00479995 0.999089 0.0423995"/>
                                          <body name="humerus_r">
                                            <inertial pos="0.018064 -0.140141 -0.012746" quat="0.407851 0.343714 -0.567755 0.627034" mass="1.99757" diaginertia="0.0128576 0.0121576 0.00239265"/>
                                            <joint name="shoulder_rot_r" range="-1.571 2.094" axis="0.00479995 0.999089 0.0423995"/>
                                            <geom name="humerus_coll_r" class="myoarm_coll" size="0.042 0.14" pos="0 -0.13 0" quat="0.707107 0.707107 0 0"/>
                                            <geom name="Elbow_PT_ECRL_wrap" class="myoarm_wrap" size="0.027" pos="-0.005 -0.3 0.005"/>
                                            <geom name="Elbow_PT_FCU_wrap" class="myoarm_wrap" size="0.015" pos="-0.005 -0.29 -0.033"/>
                                            <geom name="DELT1hh_ellipsoid" class="myoarm_wrap" size="0.03" pos="-0.0139 -0.0127 -0.0262" quat="0.83666 0.160028 0.454758 0.259973"/>
                                            <geom name="delt2hum_cylinder" class="myoarm_wrap" size="0.0109 0.12" pos="0.0017 -0.0958 0.0011" quat="0.713926 0.699514 -0.0280022 0.014313" type="cylinder"/>
                                            <geom name="delt3hum_ellipsoid" class="myoarm_wrap" size="0.01" pos="0.0019 -0.0592 0.0011" quat="0.156827 0.126209 0.749421 -0.630749"/>
                                            <geom name="SUPSP_ellipsoid" class="myoarm_wrap" size="0.02" pos="0.0002 0.0077 0.0043" quat="0.793859 0.0125049 0.0149602 -0.607789"/>
                                            <geom name="INFSP_and_TMIN_hum_head_ellipsoid" class="myoarm_wrap" size="0.02" pos="-0.0003 0.0026 0.0038" quat="0.989183 -0.142571 -0.00937337 -0.0332047" rgba="1 0 0 0"/>
                                            <geom name="infsp_new_cylinder" class="myoarm_wrap" size="0.0235 0.0575" pos="-0.0019 -0.019 0.0069" quat="0.634204 0.685268 0.103666 -0.342703" type="cylinder" rgba="1 0 0 0"/>
                                            <geom name="SUBSCAP_ellipsoid" class="myoarm_wrap" size="0.017" pos="-0.0025 0.0007 -0.0045" quat="0.881836 -0.408886 0.210176 0.104899"/>
                                            <geom name="LIGhh_s_ellipsoid" class="myoarm_wrap" size="0.02" pos="-0.001 0.003 0.003" quat="0.923956 -0.382499 0 0"/>
                                            <geom name="LIGhh_mi_ellipsoid" class="myoarm_wrap" size="0.019" pos="-0.001 0.004 0.001" quat="0.923956 -0.382499 0 0"/>
                                            <geom name="TMINhum_cylinder" class="myoarm_wrap" size="0.022 0.0565" pos="0.003 -0.0255 0.0013" quat="-0.0348606 -0.0161876 -0.671884 0.739658" type="cylinder" rgba="1 0 0 0"/>
                                            <geom name="TMAJ_LAThum_cylinder" class="myoarm_wrap" size="0.007 0.02" pos="0.0007 -0.0443 -0.0055" quat="0.560987 0.513042 -0.468432 0.45017" type="cylinder" rgba="1 0 0 0"/>
                                            <geom name="PEC12hum_cylinder" class="myoarm_wrap" size="0.009 0.035" pos="0.002 -0.0508 -0.0017" quat="0.623759 0.640765 0.289032 -0.341767" type="cylinder" rgba="1 0 0 0"/>
                                            <geom name="PEC23hh_sphere" class="myoarm_wrap" size="0.02" pos="-0.0086 0.0021 -0.0004" rgba="1 0 0 0"/>
                                            <geom name="PEC1hh_ellipsoid" class="myoarm_wrap" size="0.02" pos="-0.0037 0.0005 -0.0025" quat="0.916754 -0.32328 -0.0902682 0.216573"/>
                                            <geom name="PEC3hum_cylinder" class="myoarm_wrap" size="0.008 0.05" pos="0.0009 -0.0551 -0.0004" quat="0.495166 0.406012 -0.520135 0.565176" type="cylinder" rgba="1 0 0 0"/>
                                            <geom name="LAT_TMAJhh_cylinder" class="myoarm_wrap" size="0.007 0.0225" pos="-0.0224 0.0102 0.0094" quat="0.931143 -0.140037 -0.0596766 -0.331362" type="cylinder" rgba="1 0 0 0"/>
                                            <geom name="LAT_TMAJ2hh_sphere" class="myoarm_wrap" size="0.03" pos="-0.0016 0.0092 0.0052" quat="0.988522 -0.0615953 0.137948 0.0010005" rgba="1 0 0 0"/>
                                            <geom name="Elbow_BIC_BRD_ellipsoid" class="myoarm_wrap" size="0.015" pos="0.0019 -0.289 -0.014" quat="0.995526 -0.0630434 0.0695304 0.0108779"/>
                                            <geom name="TRIlonghh_ellipsoid" class="myoarm_wrap" size="0.02" pos="-0.0078 -0.0041 -0.0014" quat="0.414166 0.226558 -0.879857 -0.0546691"/>
                                            <geom name="TRI_cylinder" class="myoarm_wrap" size="0.016 0.05" pos="0.0028 -0.2919 -0.4219" quat="0.994531 -0.0700249 0.0022946 0.0774514" type="cylinder" rgba="1 0 0 0"/>
                                            <geom name="ANC_ellipsoid" class="myoarm_wrap" size="0.02" pos="0.0134 -0.2861 -0.0008" quat="0.86157 -0.0459397 -0.0868616 0.498038"/>
                                            <geom name="BIClong_ellipsoid" class="myoarm_wrap" size="0.02" pos="0.0033 0.005 0.0003" quat="0.227685 -0.774064 0.117793 0.578886"/>
                                            <geom name="TMAJ_LAT_PEC_CORBhh_sphere" class="myoarm_wrap" size="0.03" pos="0.0007 0.035 0.006" rgba="1 0 0 0"/>
                                            <geom name="DELT_TMAJ_LAT_PEC_CORBhh_sphere" class="myoarm_wrap" size="0.03" pos="0.0007 0 0.006"/>
                                            <geom name="CORBhum_cylinder" class="myoarm_wrap" size="0.008 0.05" pos="0.0027 -0.1202 -0.0059" quat="0.642357 -0.637406 0.335002 0.262422" type="cylinder" rgba="1 0 0 0"/>
                                            <geom name="Elbow_PT_ECRL_ellipsoid" class="myoarm_wrap" size="0.018" pos="0.003 -0.2872 -0.0069" quat="0.947273 -0.0932693 -0.0283097 0.305242"/>
                                            <geom name="LIGhh_s_ellipsoid_s_glenohum" class="myoarm_wrap" size="0.02" pos="-0.001 0.003 0.003" quat="0.923956 -0.382499 0 0"/>
                                            <geom name="LIGhh_mi_ellipsoid_m_glenohum" class="myoarm_wrap" size="0.019" pos="-0.001 0.004 0.001" quat="0.923956 -0.382499 0 0"/>
                                            <geom name="LIGhh_mi_ellipsoid_i_glenohum" class="myoarm_wrap" size="0.019" pos="-0.001 0.004 0.001" quat="0.923956 -0.382499 0 0"/>
                                            <geom name="LIGhh_s_ellipsoid_coracohum" class="myoarm_wrap" size="0.02" pos="-0.001 0.003 0.003" quat="0.923956 -0.382499 0 0"/>
                                            <geom name="DELT1hh_ellipsoid_DELT1" class="myoarm_wrap" size="0.029726" pos="-0.0279974 -0.0075035 -0.0080664" quat="0.83666 0.160028 0.454758 0.259973" rgba="1 0 0 0"/>
                                            <geom name="delt3hum_ellipsoid_DELT3" class="myoarm_wrap" size="0.0125" pos="0.0044 -0.0624 0.00443794" quat="0.156827 0.126209 0.749421 -0.630749"/>
                                            <geom name="SUPSP_ellipsoid_SUPSP" class="myoarm_wrap" size="0.0202151" pos="0.00110546 0.00820496 0.00197985" quat="0.793859 0.0125049 0.0149602 -0.607789"/>
                                            <geom name="SUBSCAP_ellipsoid_SUBSC" class="myoarm_wrap" size="0.0171729" pos="0.0028089 -0.00313613 -0.00633073" quat="0.881836 -0.408886 0.210176 0.104899"/>
                                            <geom name="INFSP_and_TMIN_hum_head_ellipsoid_TMIN" class="myoarm_wrap" size="0.025" pos="-0.000927281 -0.000469167 0.00327226" quat="0.989183 -0.142571 -0.00937337 -0.0332047" rgba="1 0 0 0"/>
                                            <geom name="PEC1hh_ellipsoid_PECM1" class="myoarm_wrap" size="0.0221545" pos="0.0013 -0.0038025 -0.00251178" quat="0.916754 -0.32328 -0.0902682 0.216573"/>
                                            <geom name="TRIlonghh_ellipsoid_TRIlong" class="myoarm_wrap" size="0.02" quat="0.414166 0.226558 -0.879857 -0.0546691"/>
                                            <geom name="ANC_ellipsoid_ANC" class="myoarm_wrap" size="0.0180029" pos="0.0121714 -0.288051 -0.00144365" quat="0.86157 -0.0459397 -0.0868616 0.498038"/>
                                            <geom name="Elbow_BIC_BRD_ellipsoid_BIClong" class="myoarm_wrap" size="0.0150371" pos="0.00296577 -0.290569 -0.0201662" quat="0.995526 -0.0630434 0.0695304 0.0108779"/>
                                            <geom name="BIClong_ellipsoid_BIClong" class="myoarm_wrap" size="0.02" pos="0.0033 0.0015 0.0015" quat="0.227685 -0.774064 0.117793 0.578886"/>
                                            <geom name="Elbow_BIC_BRD_ellipsoid_BICshort" class="myoarm_wrap" size="0.0162859" pos="0.00286868 -0.290754 0.030545" quat="0.995526 -0.0630434 0.0695304 0.0108779"/>
                                            <geom name="ElbowBICBRD_ellipsoid_wrap" class="myoarm_wrap" size="0.015 0.1" pos="0.0019 -0.289 0.054" quat="0.995524 -0.0630586 0.0695464 0.0108747" type="cylinder"/>
                                            <site name="Elbow_PT_ECRL_site_ECRL_side_r" pos="0.03 -0.2872 0.04"/>
                                            <site name="Elbow_PT_FCU_site_FCU_side_r" pos="0.03 -0.2872 -0.04"/>
                                            <site name="ECRL-P1_r" pos="-0.0073 -0.2609 0.0091"/>
                                            <site name="ECRB-P1_r" pos="0.0135 -0.2905 0.017"/>
                                            <site name="ECU-P1_r" pos="0.0008 -0.2895 0.0188"/>
                                            <site name="FCR-P1_r" pos="0.0076 -0.2781 -0.037"/>
                                            <site name="FCU-P1_r" pos="0.0022 -0.2774 -0.0388"/>
                                            <site name="PL-P1_r" pos="0.0046 -0.2752 -0.0386"/>
                                            <site name="PT-P1_r" pos="0.0036 -0.2759 -0.0365"/>
                                            <site name="FDS5-P1_r" pos="0.0042 -0.276 -0.0386"/>
                                            <site name="FDS4-P1_r" pos="0.0048 -0.2788 -0.0373"/>
                                            <site name="EDC5-P1_r" pos="-0.0004 -0.2883 0.0187"/>
                                            <site name="EDC4-P1_r" pos="-0.0016 -0.2894 0.0178"/>
                                            <site name="EDC3-P1_r" pos="0.0005 -0.2898 0.0195"/>
                                            <site name="EDC2-P1_r" pos="0.0006 -0.289 0.0187"/>
                                            <site name="EDM-P1_r" pos="0.0009 -0.2892 0.0185"/>
                                            <site name="DELT1hh_sidesite_r" pos="0.01226 -0.01367 -0.009599"/>
                                            <site name="delt3hum_sidesite_r" pos="-0.008209 -0.05929 -0.003236"/>
                                            <site name="infsp_new_sidesite_r" pos="-0.02012 0.02083 0.01693" rgba="1 0 0 0"/>
                                            <site name="TMINhum_sidesite_r" pos="-0.01993 -0.02619 -0.0003194"/>
                                            <site name="TMAJ_LAThum_sidesite_r" pos="-0.0005448 -0.04449 -0.0134"/>
                                            <site name="PEC12hum_sidesite_r" pos="0.007993 -0.05136 -0.009686"/>
                                            <site name="PEC1hh_sidesite_r" pos="0.002716 -0.01113 -0.01877"/>
                                            <site name="PEC3hum_sidesite_r" pos="0.002519 -0.05634 -0.009166"/>
                                            <site name="LAT_TMAJhh_sidesite_r" pos="-0.02747 0.004271 0.01117"/>
                                            <site name="Elbow_BIC_BRD_sidesite_r" pos="0.01774 -0.2888 -0.01624"/>
                                            <site name="TRIlonghh_sidesite_r" pos="-0.02362 -0.006026 -0.01507"/>
                                            <site name="ANC_sidesite_r" pos="0.00314 -0.3043 -0.002981"/>
                                            <site name="BIClong_sidesite_r" pos="0.01267 0.02324 0.004834"/>
                                            <site name="CORBhum_sidesite_r" pos="0.00844 -0.121 -0.01278"/>
                                            <site name="Elbow_PT_ECRL_sidesite_r" pos="0.01843 -0.2761 -0.006962"/>
                                            <site name="s_glenohum_s_glenohum-P1_r" pos="0.018 0.011 -0.009"/>
                                            <site name="LIGhh_s_ellipsoid_s_glenohum_1_sidesite_r" pos="0.00985 0.011 -0.01467"/>
                                            <site name="m_glenohum_m_glenohum-P1_r" pos="0.016 0.003 -0.012"/>
                                            <site name="LIGhh_mi_ellipsoid_m_glenohum_1_sidesite_r" pos="0.01146 0.003222 -0.01556"/>
                                            <site name="i_glenohum_i_glenohum-P1_r" pos="0.009 -0.003 -0.018"/>
                                            <site name="LIGhh_mi_ellipsoid_i_glenohum_1_sidesite_r" pos="0.009 -0.003 -0.018"/>
                                            <site name="coracohum_coracohum-P1_r" pos="0.02 0.011 -0.003"/>
                                            <site name="LIGhh_s_ellipsoid_coracohum_1_sidesite_r" pos="0.01817 0.01067 -0.006444"/>
                                            <site name="DELT1_DELT1-P1_r" pos="0.00896 -0.11883 0.00585"/>
                                            <site name="DELT1_DELT1-P2_r" pos="0.01623 -0.1033 -0.00412"/>
                                            <site name="DELT1hh_ellipsoid_DELT1_2_sidesite_r" pos="0.000809535 -0.0383736 -0.00627703"/>
                                            <site name="DELT2_DELT2-P1_r" pos="0.00461 -0.13611 0.0056"/>
                                            <site name="DELT2_DELT2-P2_r" pos="0.00623159 -0.0641952 -0.0301843"/>
                                            <site name="delt2hum_cylinder_DELT2_1_sidesite_r" pos="0.1107 0.0132 0.1101"/>
                                            <site name="DELT3_DELT3-P3_r" pos="0.00206 -0.07602 0.01045"/>
                                            <site name="delt3hum_ellipsoid_DELT3_2_sidesite_r" pos="0.0108133 -0.0711671 0.00262982"/>
                                            <site name="SUPSP_SUPSP-P1_r" pos="0.00256 0.01063 0.02593"/>
                                            <site name="SUPSP_ellipsoid_SUPSP_1_sidesite_r" pos="0.00229806 0.00847163 0.0284548"/>
                                            <site name="INFSP_INFSP-P1_r" pos="-0.00887 0.00484 0.02448"/>
                                            <site name="infsp_new_cylinder_INFSP_1_sidesite_r" pos="-0.0432342 -0.0560158 0.0141316"/>
                                            <site name="SUBSC_SUBSC-P1_r" pos="0.01403 0.0084 -0.01331"/>
                                            <site name="SUBSCAP_ellipsoid_SUBSC_1_sidesite_r" pos="0.0144482 0.0109872 -0.0101213"/>
                                            <site name="TMIN_TMIN-P1_r" pos="-0.00127 -0.01259 0.022"/>
                                            <site name="INFSP_and_TMIN_hum_head_ellipsoid_TMIN_1_sidesite_r" pos="-0.00813624 -0.010913 0.1" rgba="1 0 0 0"/>
                                            <site name="TMAJ_TMAJ-P1_r" pos="0.00998 -0.05419 -0.00568"/>
                                            <site name="TMAJ_TMAJ-P2_r" pos="-0.00625597 -0.049991 -0.0159345"/>
                                            <site name="LAT_TMAJ2hh_sphere_TMAJ_2_sidesite_r" pos="-0.0129153 -0.0208485 -0.0110803"/>
                                            <site name="TMAJ_LAThum_cylinder_TMAJ_1_sidesite_r" pos="0.0707 0.0257 0.0645"/>
                                            <site name="PECM1_PECM1-P1_r" pos="0.01169 -0.04191 0.0078"/>
                                            <site name="PECM1_PECM1-P2_r" pos="0.0210522 -0.01996 0.00793506"/>
                                            <site name="PEC1hh_ellipsoid_PECM1_2_sidesite_r" pos="0.00259407 -0.0252892 -0.00394296" rgba="1 0 0 0"/>
                                            <site name="PECM2_PECM2-P1_r" pos="0.01274 -0.04289 0.00785"/>
                                            <site name="PECM2_PECM2-P2_r" pos="0.0205641 -0.0398321 0.000623549"/>
                                            <site name="PEC12hum_cylinder_PECM2_1_sidesite_r" pos="0.092 0.0392 0.0883" rgba="1 0 0 0"/>
                                            <site name="PECM3_PECM3-P1_r" pos="0.01269 -0.04375 0.0075"/>
                                            <site name="PECM3_PECM3-P2_r" pos="0.0159398 -0.0451044 -0.0042896"/>
                                            <site name="PEC23hh_sphere_PECM3_2_sidesite_r" pos="0.0033563 -0.0186528 0.00113941" rgba="1 0 0 0"/>
                                            <site name="LAT1_LAT1-P1_r" pos="0.0105 -0.03415 -0.00653"/>
                                            <site name="LAT1_LAT1-P2_r" pos="-0.00550867 -0.0262692 -0.0129871"/>
                                            <site name="LAT_TMAJ2hh_sphere_LAT1_2_sidesite_r" pos="-0.0184999 -0.0389514 -0.024259"/>
                                            <site name="TMAJ_LAThum_cylinder_LAT1_1_sidesite_r" pos="-0.0107 -0.0257 0.0645"/>
                                            <site name="LAT2_LAT2-P1_r" pos="0.00968 -0.04071 -0.00611"/>
                                            <site name="LAT2_LAT2-P2_r" pos="-0.00769792 -0.0421159 -0.0156065"/>
                                            <site name="LAT_TMAJ2hh_sphere_LAT2_2_sidesite_r" pos="-0.0157083 -0.017011 -0.0250469" rgba="1 0 0 0"/>
                                            <site name="TMAJ_LAThum_cylinder_LAT2_1_sidesite_r" pos="0.0707 0.0257 0.0645"/>
                                            <site name="LAT3_LAT3-P1_r" pos="0.01208 -0.03922 -0.00416"/>
                                            <site name="LAT3_LAT3-P2_r" pos="-0.0116777 -0.0435673 -0.0143472"/>
                                            <site name="LAT_TMAJ2hh_sphere_LAT3_2_sidesite_r" pos="-0.014069 -0.0219399 -0.00787017"/>
                                            <site name="TMAJ_LAThum_cylinder_LAT3_1_sidesite_r" pos="0.0707 0.0257 0.0645"/>
                                            <site name="CORB_CORB-P3_r" pos="0.00743 -0.15048 -0.00782"/>
                                            <site name="CORBhum_cylinder_CORB_2_sidesite_r" pos="-0.00868897 -0.144208 -0.00172395"/>
                                            <site name="TMAJ_LAT_PEC_CORBhh_sphere_CORB_1_sidesite_r" pos="0.001864 -0.01985 -0.03068" rgba="1 0 0 0"/>
                                            <site name="TRIlong_TRIlong-P2_r" pos="-0.02714 -0.11441 -0.00664"/>
                                            <site name="TRIlong_TRIlong-P3_r" pos="-0.03184 -0.22637 -0.01217"/>
                                            <site name="TRIlong_TRIlong-P4_r" pos="-0.01743 -0.26757 -0.01208"/>
                                            <site name="TRI_cylinder_TRIlong_4_sidesite_r" pos="-0.0156503 -0.293711 0.0175748"/>
                                            <site name="TRIlonghh_ellipsoid_TRIlong_1_sidesite_r" pos="-0.0361 -0.00673 0.02277"/>
                                            <site name="TRIlong_TRIlong-P1b_r" pos="-0.0365 -0.0044 -0.0213"/>
                                            <site name="TRIlat_TRIlat-P1_r" pos="-0.00599 -0.12646 0.00428"/>
                                            <site name="TRIlat_TRIlat-P2_r" pos="-0.02344 -0.14528 0.00928"/>
                                            <site name="TRIlat_TRIlat-P3_r" pos="-0.03184 -0.22637 -0.01217"/>
                                            <site name="TRIlat_TRIlat-P4_r" pos="-0.01743 -0.26757 -0.01208"/>
                                            <site name="TRI_cylinder_TRIlat_4_sidesite_r" pos="-0.0166674 -0.285448 0.0308421"/>
                                            <site name="TRImed_TRImed-P1_r" pos="-0.00838 -0.13695 -0.00906"/>
                                            <site name="TRImed_TRImed-P2_r" pos="-0.02601 -0.15139 -0.0108"/>
                                            <site name="TRImed_TRImed-P3_r" pos="-0.03184 -0.22637 -0.01217"/>
                                            <site name="TRImed_TRImed-P4_r" pos="-0.01743 -0.26757 -0.01208"/>
                                            <site name="TRI_cylinder_TRImed_4_sidesite_r" pos="-0.00964741 -0.30644 -0.0103312"/>
                                            <site name="ANC_ANC-P1_r" pos="-0.00744 -0.28359 0.00979"/>
                                            <site name="ANC_ellipsoid_ANC_1_sidesite_r" pos="0.00142561 -0.280967 0.0164332"/>
                                            <site name="BIClong_BIClong-P3_r" pos="0.01921 0.02083 0.00828"/>
                                            <site name="BIClong_BIClong-P4_r" pos="0.02378 -0.00511 0.01201"/>
                                            <site name="BIClong_BIClong-P5_r" pos="0.01345 -0.02827 0.00136"/>
                                            <site name="BIClong_BIClong-P6_r" pos="0.01068 -0.07736 -0.00165"/>
                                            <site name="BIClong_BIClong-P7_r" pos="0.01703 -0.12125 0.00024"/>
                                            <site name="BIClong_BIClong-P8_r" pos="0.0228 -0.1754 -0.0063"/>
                                            <site name="Elbow_BIC_BRD_ellipsoid_BIClong_7_sidesite_r" pos="0.00972896 -0.273869 -0.0199478"/>
                                            <site name="BIClong_ellipsoid_BIClong_2_sidesite_r" pos="0.02337 0.01102 0.001639"/>
                                            <site name="BICshort_BICshort-P3_r" pos="0.01117 -0.07576 -0.01101"/>
                                            <site name="BICshort_BICshort-P4_r" pos="0.01703 -0.12125 -0.01079"/>
                                            <site name="BICshort_BICshort-P5_r" pos="0.0228 -0.1754 -0.0063"/>
                                            <site name="Elbow_BIC_BRD_ellipsoid_BICshort_5_sidesite_r" pos="0.0158403 -0.275971 -0.0182235"/>
                                            <site name="BRA_BRA-P1_r" pos="0.0068 -0.1739 -0.0036"/>
                                            <site name="BRD_BRD-P1_r" pos="-0.0098 -0.19963 0.00223"/>
                                            <site name="TRI_site_BRA_side_r" pos="0.0188814 -0.25991 0.0179386"/>
                                            <site name="Bicep_marker_r" class="myoarm_marker" pos="0.01591 -0.181 -0.00553"/>
                                            <site name="Elbow_Lateral_marker_r" class="myoarm_marker" pos="0.00509 -0.2806 0.02884"/>
                                            <site name="Elbow_Medial_marker_r" class="myoarm_marker" pos="-0.00407 -0.2844 -0.05408"/>
                                            <body name="ulna_r" childclass="myoarm_elbow" pos="0.0061 -0.2904 -0.0123">
                                              <inertial pos="0.00971783 -0.0959509 0.024286" quat="0.792048 0.609078 0.0156735 0.0379256" mass="1.1053" diaginertia="0.00543663 0.00523521 0.001"/>
                                              <joint name="elbow_flexion_r" range="0 2.269" axis="0.0494004 0.0366003 0.998108"/>
                                              <geom name="PQ2_cylinder" class="myoarm_wrap" size="0.007 0.05" pos="-0.0012 -0.2092 0.0428" quat="0.540392 0.481982 -0.422482 0.545141" type="cylinder"/>
                                              <geom name="PQ2_wrap" class="myoarm_wrap" size="0.007 0.005" pos="-0.0012 -0.2092 0.0428" quat="0.540178 0.481989 -0.422693 0.545183" type="cylinder"/>
                                              <geom name="ulna_coll_r" class="myoarm_coll" size="0.015 0.102286" pos="-0.0075 -0.1 0.0225" quat="0.643782 -0.7593 -0.0949124 0"/>
                                              <site name="ECU-P2_r" pos="-0.0139 -0.032 0.0295"/>
                                              <site name="ECU-P3_r" pos="-0.017 -0.0543 0.0287"/>
                                              <site name="ECU-P4_r" pos="-0.0179 -0.0957 0.0328"/>
                                              <site name="PT-P2_r" pos="0.0085 -0.0337 -0.0143"/>
                                              <site name="PT-P3_r" pos="0.0122 -0.0652 -0.0022"/>
                                              <site name="PQ-P2_r" pos="0.0019 -0.2097 0.0363"/>
                                              <site name="FDS3-P1_r" pos="-0.0067 -0.0271 -0.0019"/>
                                              <site name="FDS2-P1_r" pos="-0.0068 -0.0282 -0.0014"/>
                                              <site name="FDP5-P1_r" pos="-0.0063 -0.0321 0.0025"/>
                                              <site name="FDP4-P1_r" pos="-0.005 -0.0337 0.0027"/>
                                              <site name="FDP3-P1_r" pos="-0.0052 -0.0333 0.0021"/>
                                              <site name="FDP2-P1_r" pos="-0.0065 -0.0318 0.0028"/>
                                              <site name="EDM-P2_r" pos="-0.0098 -0.0391 0.0308"/>
                                              <site name="EDM-P3_r" pos="-0.0076 -0.0827 0.0365"/>
                                              <site name="EIP-P1_r" pos="-0.0039 -0.1665 0.0368"/>
                                              <site name="EIP-P2_r" pos="0.0017 -0.1747 0.0405"/>
                                              <site name="EPL-P1_r" pos="-0.0141 -0.0971 0.0295"/>
                                              <site name="PQ2_site_PQ_side_r" pos="-0.0012 -0.2092 0.0428"/>
                                              <site name="TRIlong_TRIlong-P5_r" pos="-0.0219 0.01046 -0.00078"/>
                                              <site name="TRIlat_TRIlat-P5_r" pos="-0.0219 0.01046 -0.00078"/>
                                              <site name="TRImed_TRImed-P5_r" pos="-0.0219 0.01046 -0.00078"/>
                                              <site name="ANC_ANC-P2_r" pos="-0.02532 -0.00124 0.006"/>
                                              <site name="SUP_SUP-P3_r" pos="-0.0136 -0.03384 0.02013"/>
                                              <site name="BRA_BRA-P4_r" pos="-0.0032 -0.0239 0.0009"/>
                                              <site name="Ulna_marker_r" class="myoarm_marker" pos="-0.01672 -0.2416 0.04782"/>
                                              <body name="radius_r" pos="0.0004 -0.0115 0.02">
                                                <inertial pos="0.0336341 -0.181559 0.0156" quat="0.770264 0.63559 0.0119833 0.0507376" mass="0.23359" diaginertia="0.001 0.001 0.001"/>
                                                <joint name="pro_sup_r" range="-1.5708 1.5708" damping="0.5" axis="-0.017161 0.992666 -0.119668"/>
                                                <geom name="radius_coll_r" class="myoarm_coll" size="0.03 0.118985" pos="0.0075 -0.11792 0.014" quat="0.664206 -0.746042 -0.0474499 0"/>
                                                <geom name="radius_coll_2_r" class="myohand_coll" size="0.02 0.121037" pos="0.02 -0.12 0.01" quat="0.661843 -0.748993 -0.031208 0"/>
                                                <geom name="radius_coll_3_r" class="myohand_coll" size="0.02 0.121912" pos="0.0025 -0.12 0.0075" quat="0.65439 -0.752088 -0.0783424 0"/>
                                                <geom name="SUP_wrap" class="myoarm_wrap" size="0.008 0.02" pos="0.0045 -0.0437 0.0059" quat="0.348354 0.118086 0.653837 -0.661213" type="cylinder"/>
                                                <geom name="PQ1_wrap" class="myoarm_wrap" size="0.01 0.005" pos="0.0281 -0.1986 0.0288" quat="0.15975 -0.156797 -0.702725 -0.675331" type="cylinder"/>
                                                <geom name="ECU_torus_wrap" class="myoarm_wrap" size="0.003" pos="-0.0163 -0.2417 0.0349" quat="0.868975 -0.476593 -0.0126204 0.132601"/>
                                                <geom name="SUP_cylinder" class="myoarm_wrap" size="0.008 0.02" pos="0.0045 -0.0437 0.0059" quat="0.348335 0.118148 0.653915 -0.661134" type="cylinder"/>
                                                <geom name="ECU_torus" class="myoarm_wrap" size="0.006" pos="-0.0163 -0.2417 0.0349" quat="0.868982 -0.476579 -0.0126339 0.132605"/>
                                                <geom name="PQ1_cylinder" class="myoarm_wrap" size="0.01 0.05" pos="0.0281 -0.1986 0.0288" quat="0.159804 -0.156915 -0.702833 -0.675179" type="cylinder"/>
                                                <site name="ECRL-P2_r" pos="0.032 -0.1346 0.0278"/>
                                                <site name="ECRL-P3_r" pos="0.0424 -0.2368 0.0362"/>
                                                <site name="ECRB-P2_r" pos="0.029 -0.1309 0.0238"/>
                                                <site name="ECRB-P3_r" pos="0.0355 -0.228 0.0394"/>
                                                <site name="ECU-P5_r" pos="-0.0142 -0.227 0.0348"/>
                                                <site name="FCR-P2_r" pos="0.0211 -0.2194 0.0013"/>
                                                <site name="FCU-P3_r" pos="0.0108 -0.2233 0.0097"/>
                                                <site name="FCU-P2_r" pos="0.0095 -0.1841 0.0005"/>
                                                <site name="PL-P2_r" pos="0.0253 -0.2392 -0.0028"/>
                                                <site name="PT-P5_r" pos="0.0254 -0.1088 0.0198"/>
                                                <site name="PT-P4_r" pos="0.0236 -0.0934 0.0094"/>
                                                <site name="PQ-P1_r" pos="0.0324 -0.2 0.0196"/>
                                                <site name="FDS5-P2_r" pos="0.0138 -0.1872 0.002"/>
                                                <site name="FDS4-P2_r" pos="0.0157 -0.1867 0.0027"/>
                                                <site name="FDS3-P2_r" pos="0.019 -0.1871 0.0042"/>
                                                <site name="FDS2-P2_r" pos="0.0214 -0.1862 0.0055"/>
                                                <site name="FDP5-P2_r" pos="0.0141 -0.1852 0.0086"/>
                                                <site name="FDP4-P2_r" pos="0.0158 -0.1863 0.008"/>
                                                <site name="FDP3-P2_r" pos="0.0191 -0.1864 0.0078"/>
                                                <site name="FDP2-P2_r" pos="0.0208 -0.1856 0.0092"/>
                                                <site name="EDC5-P3_r" pos="0.0099 -0.223 0.0362"/>
                                                <site name="EDC5-P2_r" pos="0.0013 -0.0383 0.013"/>
                                                <site name="EDC4-P3_r" pos="0.0088 -0.2237 0.0428"/>
                                                <site name="EDC4-P2_r" pos="0.0026 -0.0393 0.0144"/>
                                                <site name="EDC3-P3_r" pos="0.0144 -0.2232 0.0422"/>
                                                <site name="EDC3-P2_r" pos="0.0032 -0.0389 0.0142"/>
                                                <site name="EDC2-P3_r" pos="0.0153 -0.2231 0.042"/>
                                                <site name="EDC2-P2_r" pos="0.0023 -0.0386 0.0137"/>
                                                <site name="EDM-P4_r" pos="0.0045 -0.2264 0.0368"/>
                                                <site name="EIP-P3_r" pos="0.0108 -0.2278 0.0366"/>
                                                <site name="EPL-P2_r" pos="0.0012 -0.1367 0.0227"/>
                                                <site name="EPL-P3_r" pos="0.027 -0.2187 0.0383"/>
                                                <site name="EPL-P4_r" pos="0.0338 -0.2275 0.0461"/>
                                                <site name="EPL-P5_r" pos="0.0423 -0.2377 0.0417"/>
                                                <site name="EPB-P1_r" pos="0.0192 -0.147 0.0211"/>
                                                <site name="EPB-P2_r" pos="0.0228 -0.1586 0.0266"/>
                                                <site name="EPB-P3_r" pos="0.0383 -0.1972 0.0383"/>
                                                <site name="EPB-P4_r" pos="0.0524 -0.2361 0.027"/>
                                                <site name="FPL-P1_r" pos="0.0097 -0.0946 0.0177"/>
                                                <site name="FPL-P2_r" pos="0.0166 -0.1352 0.0192"/>
                                                <site name="FPL-P3_r" pos="0.0187 -0.1793 0.0199"/>
                                                <site name="FPL-P4_r" pos="0.038 -0.2317 0.0158"/>
                                                <site name="APL-P1_r" pos="0.0115 -0.0948 0.0168"/>
                                                <site name="APL-P2_r" pos="0.0303 -0.1397 0.0351"/>
                                                <site name="APL-P3_r" pos="0.0399 -0.1607 0.034"/>
                                                <site name="APL-P4_r" pos="0.044 -0.1784 0.0313"/>
                                                <site name="APL-P5_r" pos="0.055 -0.2308 0.0237"/>
                                                <site name="ECU_torus_site_ECU_side_r" pos="-0.0163 -0.2417 0.0349"/>
                                                <site name="SUP_sidesite_r" pos="0.01106 -0.04094 0.01141"/>
                                                <site name="ECU_sidesite_r" pos="-0.0163 -0.2417 0.0349"/>
                                                <site name="SUP_SUP-P1_r" pos="0.00996 -0.06096 0.00075"/>
                                                <site name="SUP_SUP-P2_r" pos="0.01301 -0.0517 -0.00357"/>
                                                <site name="SUP_cylinder_SUP_2_sidesite_r" pos="0.00511946 -0.043905 0.0155965"/>
                                                <site name="BIClong_BIClong-P10_r" pos="-0.00670279 -0.0291637 -0.0127257"/>
                                                <site name="BIClong_BIClong-P11_r" pos="-0.002 -0.0375 -0.002"/>
                                                <site name="BICshort_BICshort-P6_r" pos="-0.00774281 -0.0255585 -0.0131094"/>
                                                <site name="BICshort_BICshort-P7_r" pos="-0.002 -0.0375 -0.002"/>
                                                <site name="BRD_BRD-P2_r" pos="0.03577 -0.12742 0.02315"/>
                                                <site name="BRD_BRD-P3_r" pos="0.0419 -0.221 0.0224"/>
                                                <site name="Forearm_marker_r" class="myoarm_marker" pos="0.03828 -0.1133 0.0174"/>
                                                <site name="Radius_marker_r" class="myoarm_marker" pos="0.05749 -0.2272 0.02738"/>
                                                <camera name="hand_top" pos="0.02 -0.2 0.55"/>
                                                <camera name="hand_bottom" quat="0.000796327 0 1 0" pos="0.02 -0.2 -0.55"/>
                                                <camera name="hand_side_inter" quat="0.500398 0.5 0.5 0.499602" pos="0.5 -0.3 0"/>
                                                <camera name="hand_side_exter" quat="0.500398 0.5 -0.5 -0.499602" pos="-0.5 -0.3 0"/>
                                                <body name="lunate_r" childclass="myoarm_wrist" pos="0.018 -0.242 0.025">
                                                  <inertial pos="-0.000891306 -0.00917102 -0.00186901" quat="0.652495 0.412398 0.601239 0.206613" mass="0.163758" diaginertia="5.60933e-05 4.97745e-05 3.21989e-05"/>
                                                  <joint name="deviation_r" range="-0.174533 0.436332" damping="0.25"/>
                                                  <joint name="flexion_r" range="-0.785398 0.785398" damping="0.25" axis="1 0 0"/>
                                                  <geom name="WristExtensor_wrap" class="myoarm_wrap" size="0.008 0.02" pos="0.0007 0 0.003" quat="0.807649 -0.0333177 0.588355 0.0207694" type="cylinder"/>
                                                  <geom name="WristFlexor_wrap" class="myoarm_wrap" size="0.007 0.02" pos="0 -0.01 -0.004" quat="0.807649 -0.0333177 0.588355 0.0207694" type="cylinder"/>
                                                  <geom name="ExtensorEllipse_ellipsoid_wrap" class="myoarm_wrap" size="0.0237409" pos="-0.00145969 -0.0120017 -0.00892632" quat="0.977473 -0.106567 0.15459 0.0963907"/>
                                                  <geom name="FDS_ellipsoid_wrap" class="myoarm_wrap" size="0.013 0.025" pos="0.0012 -0.0057 -0.0003" quat="0.738459 -0.00267329 0.674284 -0.00349099" type="cylinder"/>
                                                  <geom name="FDP_ellipsoid_wrap" class="myoarm_wrap" size="0.013 0.025" pos="-0.0022 -0.0069 0.0032" quat="0.599868 -0.489023 0.50057 -0.387871" type="cylinder"/>
                                                  <geom name="EDM_ellipsoid_wrap" class="myoarm_wrap" size="0.014 0.018" pos="-0.0167 -0.0022 0.0048" quat="0.0131472 0.648932 0.0297787 0.76015" type="cylinder"/>
                                                  <geom name="FPL_ellipsoid_wrap" class="myoarm_wrap" size="0.015" pos="0.02 -0.025 -0.0033"/>
                                                  <geom name="ECRL_torus_wrap" class="myoarm_wrap" size="0.008" pos="0.0222 -0.0096 0.0208" quat="0.637339 0.675155 -0.168467 0.331034"/>
                                                  <geom name="ECRB_torus_wrap" class="myoarm_wrap" size="0.002" pos="0.0126 -0.0095 0.0186" quat="0.78744 0.610837 -0.011177 -0.0818018"/>
                                                  <geom name="FCR_torus_wrap" class="myoarm_wrap" size="0.0015" pos="0.0032 -0.0045 -0.019" quat="0.71204 -0.696183 -0.0894345 0.0181554"/>
                                                  <geom name="EDCL_torus_wrap" class="myoarm_wrap" size="0.004" pos="-0.0098 -0.0133 0.0148" quat="0.386237 0.907673 0.159784 0.037683"/>
                                                  <geom name="EDCR_torus_wrap" class="myoarm_wrap" size="0.003" pos="-0.0098 -0.0137 0.0166" quat="0.516906 0.814718 -0.18962 0.1819"/>
                                                  <geom name="EDCM_torus_wrap" class="myoarm_wrap" size="0.0035" pos="-0.0097 -0.0117 0.0191" quat="0.516192 0.831214 -0.100219 0.180516"/>
                                                  <geom name="EDCI_torus_wrap" class="myoarm_wrap" size="0.0035" pos="0.009 -0.0149 0.0211" quat="0.660055 0.749868 0.0267535 0.0361877"/>
                                                  <site name="ExtensorEllipse_ellipsoid_site_EIP_side_r" pos="-0.0195105 -0.00430577 0.0636576"/>
                                                  <site name="PL_ellipsoid_site_PL_side_r" pos="-0.0286005 -0.023546 -0.0168168"/>
                                                  <site name="FDS_ellipsoid_site_FDS5_side_r" pos="-0.00481002 -0.034454 -0.0213554"/>
                                                  <site name="FDS_ellipsoid_site_FDS4_side_r" pos="-0.00481002 -0.034454 -0.0213554"/>
                                                  <site name="FDS_ellipsoid_site_FDS3_side_r" pos="-0.00481002 -0.034454 -0.0213554"/>
                                                  <site name="FDS_ellipsoid_site_FDS2_side_r" pos="-0.00481002 -0.034454 -0.0213554"/>
                                                  <site name="FDP_ellipsoid_site_FDP5_side_r" pos="-0.00481002 -0.034454 -0.0213554"/>
                                                  <site name="FDP_ellipsoid_site_FDP4_side_r" pos="-0.00481002 -0.034454 -0.0213554"/>
                                                  <site name="FDP_ellipsoid_site_FDP3_side_r" pos="-0.00481002 -0.034454 -0.0213554"/>
                                                  <site name="FDP_ellipsoid_site_FDP2_side_r" pos="-0.00481002 -0.034454 -0.0213554"/>
                                                  <site name="EDM_ellipsoid_site_EDM_side_r" pos="-0.0167 0.0022 0.015"/>
                                                  <site name="FPL_ellipsoid_site_FPL_side_r" pos="0.017 -0.025 -0.0033"/>
                                                  <site name="ECRL_torus_site_ECRL_side_r" pos="0.0222 -0.0096 0.0208"/>
                                                  <site name="ECRB_torus_site_ECRB_side_r" pos="0.0126 -0.0095 0.0186"/>
                                                  <site name="FCR_torus_site_FCR_side_r" pos="0.0032 -0.0045 -0.019"/>
                                                  <site name="EDCL_torus_site_EDC5_side_r" pos="-0.0128 -0.0133 0.0148"/>
                                                  <site name="EDCR_torus_site_EDC4_side_r" pos="-0.0098 -0.0137 0.0166"/>
                                                  <site name="EDCM_torus_site_EDC3_side_r" pos="-0.0007 -0.0117 0.0191"/>
                                                  <site name="EDCI_torus_site_EDC2_side_r" pos="0.009 -0.0149 0.0211"/>
                                                  <body name="scaphoid_r" pos="0.012345 -0.004464 -0.001254">
                                                    <inertial pos="0 0 0" mass="0.02" diaginertia="0.0001 0.0001 0.0001"/>
                                                  </body>
                                                  <body name="pisiform_r" pos="-0.013388 -0.009886 -0.010593">
                                                    <inertial pos="0 0 0" mass="0.02" diaginertia="0.0001 0.0001 0.0001"/>
                                                    <site name="FCU-P4_r" pos="0.001 0.003 -0.01"/>
                                                  </body>
                                                  <body name="triquetrum_r" pos="-0.010784 -0.007499 -0.001289">
                                                    <inertial pos="0 0 0" mass="0.02" diaginertia="0.0001 0.0001 0.0001"/>
                                                  </body>
                                                  <body name="capitate_r" childclass="myoarm_fingers" pos="0.003992 -0.015054 0.002327">
                                                    <inertial pos="2.49975e-06 -4.31973e-06 1.34042e-06" quat="0.81446 0.56158 -0.125428 0.0745061" mass="0.00183854" diaginertia="7.54647e-08 6.68301e-08 3.20798e-08"/>
                                                    <site name="PL-P3_r" pos="0.0092 -0.019 -0.0175"/>
                                                    <site name="FDS5-P3_r" pos="-0.0024 -0.0139 -0.0138"/>
                                                    <site name="FDS4-P3_r" pos="-0.0008 -0.0134 -0.0136"/>
                                                    <site name="FDS3-P3_r" pos="0.0068 -0.0138 -0.014"/>
                                                    <site name="FDS2-P3_r" pos="0.0089 -0.0137 -0.0139"/>
                                                    <site name="FDP5-P3_r" pos="-0.0009 -0.0103 -0.0119"/>
                                                    <site name="FDP4-P3_r" pos="0.0011 -0.0118 -0.0118"/>
                                                    <site name="FDP3-P3_r" pos="0.0034 -0.0128 -0.0114"/>
                                                    <site name="FDP2-P3_r" pos="0.009 -0.0117 -0.0121"/>
                                                    <site name="EPL-P6_r" pos="0.0243 0.0001 0.0061"/>
                                                    <site name="EPB-P5_r" pos="0.0312 0.0026 -0.0033"/>
                                                    <site name="FPL-P5_r" pos="0.0187 0.0088 -0.0155"/>
                                                    <body name="trapezium_r" pos="0.015293 -0.004569 -0.010308">
                                                      <inertial pos="0 0 0" mass="0.02" diaginertia="0.0001 0.0001 0.0001"/>
                                                      <site name="EPL-P7_r" pos="0.0081 -0.0046 0.0099"/>
                                                      <site name="OP-P1_r" pos="-0.011 -0.005 -0.004"/>
                                                      <site name="Trpzm_site_FPL_side_r" pos="0.0125474 -0.0222585 0.00136571"/>
                                                      <site name="Trpzm_site_OP_side_r" pos="0.0125474 -0.0222585 0.00136571"/>
                                                      <site name="S_grasp_r" size="0.01" pos="-0.011 -0.06 -0.03"/>
                                                      <camera name="plam_lookat" quat="0.000796327 0 1 0" pos="-0.011 -0.06 -0.5"/>
                                                      <body name="firstmc_r" pos="0.0072 -0.0054 -0.0025">
                                                        <inertial pos="0.0078 -0.0147 -0.006" quat="0.276978 0.738061 -0.396601 0.470379" mass="0.016" diaginertia="1.51216e-06 1.48498e-06 2.12861e-07"/>
                                                        <geom name="1mcskin_r" class="myohand_coll" size="0.0095 0.0205608" pos="0.00725 -0.0126 -0.00485" quat="0.831202 -0.48566 -0.270624 0"/>
                                                        <geom name="MPthumb_wrap" class="myoarm_wrap" size="0.0085 0.01" pos="0.0177 -0.0305 -0.0143" quat="0.904577 0.123988 0.114414 -0.391506" type="cylinder"/>
                                                        <site name="EPL-P8_r" pos="0.0066 -0.0043 0.0079"/>
                                                        <site name="EPL-P9_r" pos="0.0216 -0.0242 -0.0053"/>
                                                        <site name="EPB-P6_r" pos="0.0144 -0.0034 -0.004"/>
                                                        <site name="EPB-P7_r" pos="0.0217 -0.023 -0.0114"/>
                                                        <site name="FPL-P7_r" pos="-0.0061 -0.0162 -0.0094"/>
                                                        <site name="FPL-P8_r" pos="0.0021 -0.023 -0.0096"/>
                                                        <site name="APL-P6_r" pos="0 0.006 -0.01"/>
                                                        <site name="APL-P7_r" pos="0.0063 0.0032 -0.0059"/>
                                                        <site name="APL-P8_r" pos="0.0083 -0.0059 -0.006"/>
                                                        <site name="OP-P2_r" pos="0.011 -0.03 -0.016"/>
                                                        <site name="MPthumb_site_EPB_side_r" pos="0.0252901 -0.0179637 -0.00935966"/>
                                                        <site name="MPthumb_site_FPL_side_r" pos="0.0177 -0.0305 -0.0143"/>
                                                        <body name="proximal_thumb_r" pos="0.0165 -0.0292 -0.0127">
                                                          <inertial pos="0.0096 -0.0163 -0.0063" quat="0.399544 0.661622 0.577435 0.26304" mass="0.0079" diaginertia="4.2e-07 4.2e-07 4.2e-07"/>
                                                          <geom name="proximal_thumb_coll_r" class="myohand_coll" size="0.0085 0.0155629" pos="0.007 -0.01295 -0.00505" quat="0.813784 -0.511257 -0.276355 0"/>
                                                          <geom name="IPthumb_wrap" class="myoarm_wrap" size="0.0045 0.005" pos="0.0121 -0.0302 -0.0096" quat="0.987395 0.151909 -0.000296583 0.044437" type="cylinder"/>
                                                          <site name="EPL-P10_r" pos="0.0115 -0.0036 0.0016"/>
                                                          <site name="EPL-P11_r" pos="0.0192 -0.0265 -0.0104"/>
                                                          <site name="EPB-P8_r" pos="0.0093 -0.0062 -0.0056"/>
                                                          <site name="FPL-P9_r" pos="-0.0045 -0.0184 -0.0051"/>
                                                          <site name="FPL-P10_r" pos="0.0059 -0.026 -0.0111"/>
                                                          <site name="IPthumb_site_EPL_side_r" pos="0.0167862 -0.030399 -0.0079041"/>
                                                          <site name="IPthumb_site_FPL_side_r" pos="0.00820158 -0.028993 -0.00586527"/>
                                                          <body name="distal_thumb_r" pos="0.014 -0.0259 -0.0101">
                                                            <inertial pos="0.0056 -0.0104 -0.0044" quat="0.424708 0.820473 -0.17592 0.339851" mass="0.003" diaginertia="6e-08 5e-08 2e-08"/>
                                                            <geom name="distal_thumb_coll_r" class="myohand_coll" size="0.0065 0.0108743" pos="0.005 -0.009 -0.0035" quat="0.812976 -0.509019 -0.282788 0"/>
                                                            <geom name="distal_thumb_coll_2_r" class="myohand_coll" size="0.007 0.0055 0.002" pos="0.015 -0.018 -0.007" quat="0.466903 0.531065 0.466454 0.531406" type="ellipsoid" rgba="1 1 1 0.8"/>
                                                            <site name="EPL-P12_r" pos="0.0054 -0.0071 -0.0046"/>
                                                            <site name="FPL-P11_r" pos="0.0024 -0.0113 -0.0041"/>
                                                            <site name="THtip_r" size="0.005" pos="0.01 -0.02 -0.008" rgba="0.8 0 0 1"/>
                                                          </body>
                                                        </body>
                                                      </body>
                                                    </body>
                                                    <body name="trapezoid_r" pos="0.009143 -0.004062 -0.002464">
                                                      <inertial pos="0 0 0" mass="0.02" diaginertia="0.0001 0.0001 0.0001"/>
                                                    </body>
                                                    <body name="hamate_r" pos="-0.010969 -0.002495 -0.00075">
                                                      <inertial pos="0 0 0" mass="0.02" diaginertia="0.0001 0.0001 0.0001"/>
                                                      <site name="APL_torus_site_APL_side_r" pos="0.0082 0.0023 -0.0101"/>
                                                    </body>
                                                    <body name="secondmc_r" pos="0.014685 -0.03762 0.005032">
                                                      <inertial pos="0 0 0" mass="0.02" diaginertia="0.0001 0.0001 0.0001"/>
                                                      <geom name="2mcskin_coll_r" class="myohand_coll" size="0.01 0.028" quat="0.757726 0.646349 0.0892393 0.0109849"/>
                                                      <geom name="2ndmcp_ellipsoid_wrap" class="myoarm_wrap" size="0.0065 0.005" pos="0.0058 -0.0294 0.0007" quat="0.719454 -0.0962197 -0.643238 0.243664" type="cylinder"/>
                                                      <site name="ECRL-P4_r" pos="0.0025 0.0164 0.0008"/>
                                                      <site name="FCR-P3_r" pos="-0.0034 0.0192 -0.0092"/>
                                                      <site name="FDS2-P4_r" pos="-0.0041 -0.0002 -0.0048"/>
                                                      <site name="FDS2-P5_r" pos="0.0049 -0.0138 -0.0007"/>
                                                      <site name="FDP2-P4_r" pos="-0.0043 0.0066 -0.0025"/>
                                                      <site name="FDP2-P5_r" pos="0.0041 -0.016 -0.0042"/>
                                                      <site name="EDC2-P4_r" pos="0.0031 -0.0295 0.0124"/>
                                                      <site name="EIP-P4_r" pos="-0.0108 0.0153 0.0068"/>
                                                      <site name="EIP-P5_r" pos="0.0044 -0.026 0.0128"/>
                                                      <site name="RI2-P1_r" pos="-0.0041 -0.0002 -0.0048"/>
                                                      <site name="RI2-P2_r" pos="0.0091 -0.02 -0.0049"/>
                                                      <site name="LU_RB2-P1_r" pos="-0.0041 -0.0002 -0.0048"/>
                                                      <site name="LU_RB2-P2_r" pos="0.0102 -0.0265 0"/>
                                                      <site name="UI_UB2-P1_r" pos="-0.0041 -0.0002 -0.0048"/>
                                                      <site name="UI_UB2-P2_r" pos="-0.0033 -0.0294 -0.0001"/>
                                                      <site name="2ndmcp_ellipsoid_site_FDS2_side_r"/>
                                                      <site name="2ndmcp_ellipsoid_site_FDP2_side_r" pos="0.0058 -0.0294 -0.0087"/>
                                                      <site name="2ndmcp_ellipsoid_site_EDC2_side_r" pos="0.0058 -0.0294 0.0087"/>
                                                      <site name="2ndmcp_ellipsoid_site_EIP_side_r" pos="0.0058 -0.0294 0.0087"/>
                                                      <site name="2ndmcp_ellipsoid_site_RI2_side_r" pos="-0.0107522 -0.0332733 0.00473501"/>
                                                      <body name="2proxph_r" pos="0.003501 -0.028243 0.00362">
                                                        <inertial pos="0 0 0" mass="0.01" diaginertia="0.0001 0.0001 0.0001"/>
                                                        <geom name="proxph2_coll_r" class="myohand_coll" size="0.009 0.02" pos="0.004 -0.021 0.00362" quat="0.743646 0.641407 0.170361 -0.0810239"/>
                                                        <geom name="Secondpm_wrap" class="myoarm_wrap" size="0.0042 0.005" pos="0.0075 -0.0407 0.0061" quat="0.731792 0.0341239 -0.68058 0.0113202" type="cylinder"/>
                                                        <site name="FDS2-P6_r" pos="0.0013 -0.0084 -0.012"/>
                                                        <site name="FDS2-P7_r" pos="0.0064 -0.0368 0.0023"/>
                                                        <site name="FDP2-P6_r" pos="0.0033 -0.0202 -0.005"/>
                                                        <site name="FDP2-P7_r" pos="0.0063 -0.0343 -0.0006"/>
                                                        <site name="EDC2-P5_r" pos="0.002 -0.01 0.007"/>
                                                        <site name="EDC2-P6_r" pos="0.007 -0.038 0.012"/>
                                                        <site name="EIP-P6_r" pos="0.0017 -0.0103 0.0095"/>
                                                        <site name="EIP-P7_r" pos="0.0071 -0.0413 0.0141"/>
                                                        <site name="RI2-P3_r" pos="0.007 -0.0067 -0.0001"/>
                                                        <site name="LU_RB2-P3_r" pos="0.0084 -0.0083 0"/>
                                                        <site name="LU_RB2-P4_r" pos="0.0113 -0.0339 0.0094"/>
                                                        <site name="UI_UB2-P3_r" pos="-0.0043 -0.0159 0.0024"/>
                                                        <site name="UI_UB2-P4_r" pos="0.001 -0.0394 0.0111"/>
                                                        <site name="Secondpm_site_EDC2_side_r" pos="0.0075 -0.0407 0.0121"/>
                                                        <site name="Secondpm_site_EIP_side_r" pos="0.00869283 -0.0401863 0.0131834"/>
                                                        <site name="Secondpm_site_LU_RB2_side_r" pos="0.075 -0.0507 0.01"/>
                                                        <site name="Secondpm_site_UI_UB2_side_r" pos="0.0147187 -0.0418367 0.0110691"/>
                                                        <body name="midph2_r" pos="0.00751 -0.041273 0.007326">
                                                          <inertial pos="0 0 0" mass="0.003" diaginertia="0.0001 0.0001 0.0001"/>
                                                          <geom name="midph2_coll_r" class="myohand_coll" size="0.008 0.012" pos="0.0013 -0.012 0" quat="0.72705 0.660674 0.168783 -0.0801334"/>
                                                          <geom name="Secondmd_wrap" class="myoarm_wrap" size="0.003 0.005" pos="0.0036 -0.0243 0.0003" quat="0.749819 -0.0209733 -0.656264 0.0815428" type="cylinder"/>
                                                          <site name="EIP-P8_r" pos="0.0012 -0.009 0.006"/>
                                                          <site name="EIP-P9_r" pos="0.004 -0.026 0.004"/>
                                                          <site name="FDS2-P8_r" pos="-0.0002 -0.0088 -0.0041"/>
                                                          <site name="FDP2-P8_r" pos="0.0006 -0.0088 -0.0058"/>
                                                          <site name="FDP2-P9_r" pos="0.0043 -0.0196 -0.0035"/>
                                                          <site name="EDC2-P7_r" pos="-0.0009 -0.0046 0.0074"/>
                                                          <site name="EDC2-P8_r" pos="0.003 -0.0249 0.0048"/>
                                                          <site name="LU_RB2-P5_r" pos="0.006 -0.008 0.001"/>
                                                          <site name="LU_RB2-P6_r" pos="0.006 -0.021 0.002"/>
                                                          <site name="UI_UB2-P5_r" pos="-0.0041 -0.0066 0.0038"/>
                                                          <site name="UI_UB2-P6_r" pos="0.001 -0.023 0.003"/>
                                                          <site name="Secondmd_site_EDC2_side_r" pos="0.00435202 -0.0234011 0.00618443"/>
                                                          <site name="Secondmd_site_EIP_side_r" pos="0.00435202 -0.0234011 0.00618443"/>
                                                          <body name="distph2_r" pos="0.003333 -0.024888 0.00122">
                                                            <inertial pos="0 0 0" mass="0.002" diaginertia="0.0001 0.0001 0.0001"/>
                                                            <geom name="distph2_coll_r" class="myohand_coll" size="0.007 0.008" pos="0.001 -0.008 0" quat="0.72705 0.660674 0.168783 -0.0801334"/>
                                                            <geom name="distph2_coll_2_r" class="myohand_coll" size="0.005 0.008 0.002" pos="0.003 -0.018 0.0055" quat="0.990593 0.103155 0.0421185 0.0794378" type="ellipsoid" rgba="1 1 1 0.8"/>
                                                            <site name="FDP2-P10_r" pos="0.0007 -0.0056 -0.004"/>
                                                            <site name="EDC2-P9_r" pos="0 -0.0056 0.0034"/>
                                                            <site name="EIP-P10_r" pos="0.001 -0.004 0.003"/>
                                                            <site name="EIP-P11_r" pos="0.0026 -0.0123 0.0027"/>
                                                            <site name="IFtip_r" size="0.005" pos="0.002 -0.018 0" rgba="0 0.8 0 1"/>
                                                          </body>
                                                        </body>
                                                      </body>
                                                    </body>
                                                    <body name="thirdmc_r" pos="0.000477 -0.039239 0.007377">
                                                      <inertial pos="0 0 0" mass="0.02" diaginertia="0.0001 0.0001 0.0001"/>
                                                      <geom name="3mcskin_coll_r" class="myohand_coll" size="0.01 0.028" quat="0.758352 0.651826 0.00379179 0.00325916"/>
                                                      <geom name="3rdmcp_ellipsoid_wrap" class="myoarm_wrap" size="0.0065 0.005" pos="0.0016 -0.0271 0.0001" quat="-0.608193 -0.26712 0.69265 0.281041" type="cylinder"/>
                                                      <site name="ECRB-P4_r" pos="0.0045 0.0279 0.0011"/>
                                                      <site name="PL-P4_r" pos="0.0018 0.0083 -0.0024"/>
                                                      <site name="FDS4-P4_r" pos="-0.0091 0.0054 -0.0108"/>
                                                      <site name="FDS3-P4_r" pos="0.0013 0.0064 -0.0095"/>
                                                      <site name="FDS3-P5_r" pos="0.0024 -0.0244 -0.0104"/>
                                                      <site name="FDP4-P4_r" pos="-0.0104 0.0047 -0.008"/>
                                                      <site name="FDP3-P4_r" pos="-0.0013 0.0061 -0.0084"/>
                                                      <site name="FDP3-P5_r" pos="0.0019 -0.0151 -0.0068"/>
                                                      <site name="EDC3-P4_r" pos="-0.0007 -0.0263 0.0112"/>
                                                      <site name="RI3-P1_r" pos="0.0013 0.0064 -0.0095"/>
                                                      <site name="RI3-P2_r" pos="0.0096 -0.0027 -0.0048"/>
                                                      <site name="LU_RB3-P1_r" pos="0.0013 0.0064 -0.0095"/>
                                                      <site name="LU_RB3-P2_r" pos="0.0102 -0.0232 -0.0008"/>
                                                      <site name="UI_UB3-P1_r" pos="0.0013 0.0064 -0.0095"/>
                                                      <site name="UI_UB3-P2_r" pos="-0.0031 -0.0248 -0.0034"/>
                                                      <site name="RI4-P1_r" pos="-0.0091 0.0054 -0.0108"/>
                                                      <site name="LU_RB4-P1_r" pos="-0.0091 0.0054 -0.0108"/>
                                                      <site name="UI_UB4-P1_r" pos="-0.0091 0.0054 -0.0108"/>
                                                      <site name="RI5-P1_r" pos="-0.0091 0.0054 -0.0108"/>
                                                      <site name="LU_RB5-P1_r" pos="-0.0091 0.0254 -0.0108"/>
                                                      <site name="UI_UB5-P1_r" pos="-0.0201 0.0254 -0.0158"/>
                                                      <site name="3rdmcp_ellipsoid_site_FDS3_side_r" pos="0.0015 -0.025 0.002"/>
                                                      <site name="3rdmcp_ellipsoid_site_FDP3_side_r" pos="0.0015 -0.025 0.002"/>
                                                      <site name="3rdmcp_ellipsoid_site_EDC3_side_r" pos="0.0016 -0.0291 0.0081"/>
                                                      <site name="3rdmcp_ellipsoid_site_LU_RB3_side_r"/>
                                                      <body name="3proxph_r" pos="0.00024 -0.02629 0.001778">
                                                        <inertial pos="0 0 0" mass="0.01" diaginertia="0.0001 0.0001 0.0001"/>
                                                        <geom name="proxph3_coll_r" class="myohand_coll" size="0.009 0.022" pos="0.001 -0.022 0.004" quat="0.723001 0.668192 0.134859 -0.112259"/>
                                                        <geom name="Thirdpm_wrap" class="myoarm_wrap" size="0.004 0.005" pos="0.0017 -0.0439 0.005" quat="0.700673 0.00645453 -0.712452 0.0377825" type="cylinder"/>
                                                        <site name="FDS3-P6_r" pos="0.0006 -0.0146 -0.0088"/>
                                                        <site name="FDS3-P7_r" pos="0.0045 -0.0376 -0.0021"/>
                                                        <site name="FDP3-P6_r" pos="0.0007 -0.0158 -0.0081"/>
                                                        <site name="FDP3-P7_r" pos="0.0024 -0.0364 -0.0005"/>
                                                        <site name="EDC3-P5_r" pos="-0.0012 -0.0122 0.0107"/>
                                                        <site name="EDC3-P6_r" pos="0.0017 -0.0414 0.0113"/>
                                                        <site name="RI3-P3_r" pos="0.0076 -0.0117 0.0005"/>
                                                        <site name="LU_RB3-P3_r" pos="0.0068 -0.022 0.0073"/>
                                                        <site name="LU_RB3-P4_r" pos="0.0058 -0.0447 0.0076"/>
                                                        <site name="UI_UB3-P3_r" pos="-0.0012 -0.0183 -0.0093"/>
                                                        <site name="UI_UB3-P4_r" pos="-0.0043 -0.0428 0.0069"/>
                                                        <site name="Thirdpm_site_EDC3_side_r" pos="0.00155575 -0.04355 0.012991"/>
                                                        <site name="Thirdpm_site_LU_RB3_side_r" pos="0.00155575 -0.04355 0.012991"/>
                                                        <site name="Thirdpm_site_UI_UB3_side_r" pos="0.00155575 -0.04355 0.012991"/>
                                                        <body name="midph3_r" pos="0.00165 -0.044211 0.00623">
                                                          <inertial pos="0 0 0" mass="0.002" diaginertia="0.0001 0.0001 0.0001"/>
                                                          <geom name="midph3_coll_r" class="myohand_coll" size="0.008 0.014" pos="0.0012 -0.014 0" quat="0.706847 0.684988 0.142874 -0.103663"/>
                                                          <geom name="Thirdmd_wrap" class="myoarm_wrap" size="0.003 0.005" pos="0.0014 -0.0289 0.0012" quat="0.708186 -0.0221627 -0.701515 0.0765368" type="cylinder"/>
                                                          <site name="FDS3-P8_r" pos="0.0002 -0.0107 -0.0054"/>
                                                          <site name="FDP3-P8_r" pos="0.0016 -0.0115 -0.0051"/>
                                                          <site name="FDP3-P9_r" pos="0.0021 -0.0214 -0.0021"/>
                                                          <site name="EDC3-P7_r" pos="0.0004 -0.0042 0.0062"/>
                                                          <site name="EDC3-P8_r" pos="0.0011 -0.029 0.0051"/>
                                                          <site name="LU_RB3-P5_r" pos="0.0049 -0.0116 0.0035"/>
                                                          <site name="UI_UB3-P5_r" pos="-0.0054 -0.0077 0.006"/>
                                                          <site name="Thirdmd_site_EDC3_side_r" pos="0.00142423 -0.028063 0.00714128"/>
                                                          <body name="distph3_r" pos="0.001365 -0.029047 0.001954">
                                                            <inertial pos="0 0 0" mass="0.002" diaginertia="0.0001 0.0001 0.0001"/>
                                                            <geom name="distph3_coll_r" class="myohand_coll" size="0.007 0.008" pos="0.0013 -0.009 -0.002" quat="0.696489 0.717132 0.0174159 0.017932"/>
                                                            <geom name="distph3_coll_2_r" class="myohand_coll" size="0.0055 0.008 0.002" pos="0.002 -0.019 0.003" quat="0.995004 0.0998334 0 0" type="ellipsoid" rgba="1 1 1 0.8"/>
                                                            <site name="FDP3-P10_r" pos="0.0008 -0.004 -0.002"/>
                                                            <site name="EDC3-P9_r" pos="0.0008 -0.0058 0.0041"/>
                                                            <site name="MFtip_r" size="0.005" pos="0.002 -0.019 -0.001" rgba="0 0 0.8 1"/>
                                                          </body>
                                                        </body>
                                                      </body>
                                                    </body>
                                                    <body name="fourthmc_r" pos="-0.012046 -0.040519 0.003513">
                                                      <inertial pos="0 0 0" mass="0.02" diaginertia="0.0001 0.0001 0.0001"/>
                                                      <geom name="4mcski_r" class="myohand_coll" size="0.0095 0.026" pos="0.001 0.002 0" quat="0.71385 0.699156 -0.0285692 -0.0279812"/>
                                                      <geom name="4thmcp_ellipsoid_wrap" class="myoarm_wrap" size="0.0065 0.005" pos="-0.0003 -0.0254 -0.0003" quat="0.562021 -0.225806 -0.785857 0.124787" type="cylinder"/>
                                                      <site name="FDS5-P4_r" pos="-0.0029 0.0085 -0.0121"/>
                                                      <site name="FDS4-P5_r" pos="0.002 -0.0138 -0.006"/>
                                                      <site name="FDP5-P4_r" pos="-0.0069 0.0089 -0.0062"/>
                                                      <site name="FDP4-P5_r" pos="-0.0006 -0.0136 -0.0063"/>
                                                      <site name="EDC4-P4_r" pos="-0.0004 -0.0207 0.0095"/>
                                                      <site name="RI4-P2_r" pos="0.0079 -0.0144 -0.0003"/>
                                                      <site name="LU_RB4-P2_r" pos="0.0032 -0.0224 -0.0008"/>
                                                      <site name="UI_UB4-P2_r" pos="-0.0048 -0.0241 -0.0044"/>
                                                      <site name="4thmcp_ellipsoid_site_FDS4_side_r" pos="-0.002 -0.024 0.002"/>
                                                      <site name="4thmcp_ellipsoid_site_FDP4_side_r" pos="-0.002 -0.024 0.002"/>
                                                      <site name="4thmcp_ellipsoid_site_EDC4_side_r" pos="-0.0003 -0.0254 0.0083"/>
                                                      <site name="4thmcp_ellipsoid_site_UI_UB4_side_r" pos="-0.0107758 -0.0261555 -0.00498369"/>
                                                      <body name="4proxph_r" pos="-0.00183 -0.023689 -0.000173">
                                                        <inertial pos="0 0 0" mass="0.01" diaginertia="0.0001 0.0001 0.0001"/>
                                                        <geom name="proxph4_coll_r" class="myohand_coll" size="0.0085 0.018" pos="-0.001 -0.02 0.0008" quat="0.706822 0.70626 -0.028288 -0.0282655"/>
                                                        <geom name="Fourthpm_wrap" class="myoarm_wrap" size="0.004 0.005" pos="-0.0033 -0.0401 -0.0001" quat="0.35623 -0.660837 -0.527455 0.397727" type="cylinder"/>
                                                        <site name="FDS4-P6_r" pos="0.0001 -0.0127 -0.0075"/>
                                                        <site name="FDS4-P7_r" pos="0.0006 -0.0361 -0.001"/>
                                                        <site name="FDP4-P6_r" pos="-0.0012 -0.012 -0.0088"/>
                                                        <site name="FDP4-P7_r" pos="-0.0034 -0.0332 -0.0019"/>
                                                        <site name="EDC4-P5_r" pos="-0.002 -0.0084 0.0088"/>
                                                        <site name="EDC4-P6_r" pos="-0.0038 -0.038 0.0048"/>
                                                        <site name="RI4-P3_r" pos="0.0031 -0.0243 0.0001"/>
                                                        <site name="LU_RB4-P3_r" pos="0.0002 -0.0146 0.0006"/>
                                                        <site name="LU_RB4-P4_r" pos="0.0013 -0.0403 0.0041"/>
                                                        <site name="UI_UB4-P3_r" pos="-0.0042 -0.0212 -0.0055"/>
                                                        <site name="UI_UB4-P4_r" pos="-0.0089 -0.0388 0.0018"/>
                                                        <site name="Fourthpm_site_EDC4_side_r" pos="0.00028232 -0.0402561 0.008299"/>
                                                        <site name="Fourthpm_site_UI_UB4_side_r" pos="-0.0089 -0.0388 0.0018"/>
                                                        <body name="midph4_r" pos="-0.003528 -0.040255 0.001345">
                                                          <inertial pos="0 0 0" mass="0.003" diaginertia="0.0001 0.0001 0.0001"/>
                                                          <geom name="midph4_coll_r" class="myohand_coll" size="0.0075 0.01" pos="0 -0.012 -0.001" quat="0.703282 0.709785 -0.0281463 -0.0284066"/>
                                                          <geom name="Fourthmd_wrap" class="myoarm_wrap" size="0.003 0.005" pos="-0.0021 -0.0247 -0.0001" quat="0.524748 -0.0852157 -0.846667 0.0230782" type="cylinder"/>
                                                          <site name="FDS4-P8_r" pos="0 -0.0119 -0.0018"/>
                                                          <site name="FDP4-P8_r" pos="0.0023 -0.0071 -0.006"/>
                                                          <site name="FDP4-P9_r" pos="-0.0007 -0.0197 -0.0013"/>
                                                          <site name="EDC4-P7_r" pos="-0.0019 -0.0058 0.0088"/>
                                                          <site name="EDC4-P8_r" pos="-0.004 -0.026 0.006"/>
                                                          <site name="LU_RB4-P5_r" pos="0.0043 -0.0045 0.0043"/>
                                                          <site name="UI_UB4-P5_r" pos="-0.0058 -0.004 0.0034"/>
                                                          <site name="Fourthmd_site_EDC4_side_r" pos="-0.0021 -0.0247 0.0061" rgba="1 0 0 1"/>
                                                          <body name="distph4_r" pos="-0.002317 -0.024789 0.000563">
                                                            <inertial pos="0 0 0" mass="0.002" diaginertia="0.0001 0.0001 0.0001"/>
                                                            <geom name="distph4_coll_r" class="myohand_coll" size="0.0068 0.008" pos="0 -0.01 -0.002" quat="0.695836 0.71646 -0.0348208 -0.0358529"/>
                                                            <geom name="distph4_coll_2_r" class="myohand_coll" size="0.005 0.008 0.002" pos="-0.004 -0.019 0.003" quat="0.964072 0.0967298 -0.246168 -0.0246992" type="ellipsoid" rgba="1 1 1 0.8"/>
                                                            <site name="FDP4-P10_r" pos="0.0002 -0.014 -0.0022"/>
                                                            <site name="EDC4-P9_r" pos="-0.001 -0.008 0.003"/>
                                                            <site name="RFtip_r" size="0.005" pos="-0.001 -0.018 0.001" rgba="0.8 0.8 0 1"/>
                                                          </body>
                                                        </body>
                                                      </body>
                                                    </body>
                                                    <body name="fifthmc_r" pos="-0.021896 -0.034683 -0.004218">
                                                      <inertial pos="0 0 0" mass="0.02" diaginertia="0.0001 0.0001 0.0001"/>
                                                      <geom name="5mcskin_r" class="myohand_coll" size="0.0095 0.024" pos="0.001 0.002 -0.001" quat="0.695235 0.715841 -0.0452541 -0.0465953"/>
                                                      <geom name="5thmcp_ellipsoid_wrap" class="myoarm_wrap" size="0.0065 0.005" pos="-0.0004 -0.0218 -0.0037" quat="0.442485 -0.205619 -0.870066 -0.070096" type="cylinder"/>
                                                      <site name="ECU-P6_r" pos="-0.0006 0.0207 0.0029"/>
                                                      <site name="FCU-P5_r" pos="0.0015 0.017 -0.0033"/>
                                                      <site name="FDS5-P5_r" pos="-0.00010445 -0.01308 -0.00952"/>
                                                      <site name="FDP5-P5_r" pos="0.001 -0.013 -0.0087"/>
                                                      <site name="EDC5-P4_r" pos="-0.0013 -0.0182 0.0057"/>
                                                      <site name="EDM-P5_r" pos="0.0013 0.0244 0.0079"/>
                                                      <site name="EDM-P6_r" pos="-0.0054 -0.0185 0.0032"/>
                                                      <site name="RI5-P2_r" pos="0.0061 -0.0149 -0.0066"/>
                                                      <site name="LU_RB5-P2_r" pos="0.0061 -0.0199 -0.0002"/>
                                                      <site name="UI_UB5-P2_r" pos="-0.0051 -0.0197 -0.0076"/>
                                                      <site name="5thmcp_ellipsoid_site_FDS5_side_r" pos="0.00787277 -0.0230374 -0.0115918"/>
                                                      <site name="5thmcp_ellipsoid_site_FDP5_side_r" pos="-0.0107453 -0.0256233 -0.000443011"/>
                                                      <site name="5thmcp_ellipsoid_site_EDC5_side_r" pos="-0.0101211 -0.0279141 -0.00430677"/>
                                                      <site name="5thmcp_ellipsoid_site_LU_RB5_side_r" pos="-0.00890322 -0.0194098 -0.0110643"/>
                                                      <site name="5thmcp_ellipsoid_site_UI_UB5_side_r" pos="0.00407413 -0.0225573 -0.0142669"/>
                                                      <body name="5proxph_r" pos="-0.001597 -0.021431 -0.001496">
                                                        <inertial pos="0 0 0" mass="0.005" diaginertia="0.0001 0.0001 0.0001"/>
                                                        <geom name="5proxph_coll_r" class="myohand_coll" size="0.008 0.016" pos="-0.003 -0.018 -0.002" quat="0.666629 0.743713 -0.0333592 -0.0372166"/>
                                                        <geom name="Fifthpm_wrap" class="myoarm_wrap" size="0.004 0.005" pos="-0.0046 -0.0349 -0.0042" quat="0.4295 -0.0398509 -0.90052 -0.0548241" type="cylinder"/>
                                                        <site name="EDM-P7_r" pos="-0.0054 -0.0324 0.0001"/>
                                                        <site name="FDS5-P6_r" pos="-0.0017 -0.0149 -0.0071"/>
                                                        <site name="FDS5-P7_r" pos="-0.0025 -0.0259 -0.0054"/>
                                                        <site name="FDP5-P6_r" pos="-0.001 -0.0137 -0.0051"/>
                                                        <site name="FDP5-P7_r" pos="-0.0005 -0.0291 -0.008"/>
                                                        <site name="EDC5-P5_r" pos="-0.0045 -0.0123 0.0063"/>
                                                        <site name="EDC5-P6_r" pos="-0.0079 -0.0322 0.0025"/>
                                                        <site name="RI5-P3_r" pos="0.0047 -0.0143 0.0023"/>
                                                        <site name="LU_RB5-P3_r" pos="0.0035 -0.0131 0.002"/>
                                                        <site name="LU_RB5-P4_r" pos="-0.0032 -0.0372 0.0031"/>
                                                        <site name="UI_UB5-P3_r" pos="-0.0031 -0.0177 -0.0079"/>
                                                        <site name="UI_UB5-P4_r" pos="-0.0107 -0.0359 -0.0032"/>
                                                        <site name="Fifthpm_site_EDC5_side_r" pos="-0.0026 -0.0399 -0.0022"/>
                                                        <site name="Fifthpm_site_LU_RB5_side_r" pos="-0.0032 -0.0372 0.0031"/>
                                                        <site name="Fifthpm_site_UI_UB5_side_r" pos="-0.0107 -0.0359 -0.0032"/>
                                                        <body name="midph5_r" pos="-0.005279 -0.035563 -0.002879">
                                                          <inertial pos="0 0 0" mass="0.002" diaginertia="0.0001 0.0001 0.0001"/>
                                                          <geom name="5midph_coll_r" class="myohand_coll" size="0.007 0.009" pos="-0.001 -0.011 -0.0025" quat="0.666262 0.743303 -0.0400237 -0.0446518"/>
                                                          <geom name="Fifthmd_wrap" class="myoarm_wrap" size="0.003 0.005" pos="-0.0025 -0.0205 -0.0025" quat="0.35929 -0.0253303 -0.929016 -0.0848458" type="cylinder"/>
                                                          <site name="FDS5-P8_r" pos="0.0011 -0.0182 -0.0046"/>
                                                          <site name="FDP5-P8_r" pos="-0.001 -0.009 -0.004"/>
                                                          <site name="FDP5-P9_r" pos="-0.001 -0.016 -0.004"/>
                                                          <site name="EDC5-P7_r" pos="-0.005 -0.01 0.002"/>
                                                          <site name="EDC5-P8_r" pos="-0.005 -0.021 0"/>
                                                          <site name="LU_RB5-P5_r" pos="-0.0007 -0.0167 0.0017"/>
                                                          <site name="UI_UB5-P5_r" pos="-0.005 -0.016 -0.002"/>
                                                          <site name="Fifthmd_site_EDC5_side_r" pos="-0.00694323 -0.0205834 0.00153122"/>
                                                          <site name="EDM-P8_r" pos="-0.002 -0.003 0.003"/>
                                                          <body name="distph5_r" pos="-0.002871 -0.020677 -0.002243">
                                                            <inertial pos="0 0 0" mass="0.001" diaginertia="0.0001 0.0001 0.0001"/>
                                                            <geom name="5distph_coll_r" class="myohand_coll" size="0.006 0.007" pos="-0.0002 -0.009 -0.002" quat="0.677709 0.73363 -0.0339137 -0.0367121"/>
                                                            <geom name="5distph_coll_2_r" class="myohand_coll" size="0.0045 0.006 0.002" pos="-0.005 -0.018 0" quat="0.91646 0.0919527 -0.387473 -0.038877" type="ellipsoid" rgba="1 1 1 0.8"/>
                                                            <site name="FDP5-P10_r" pos="-0.0003 -0.0139 -0.0048"/>
                                                            <site name="EDC5-P9_r" pos="-0.002 -0.007 0"/>
                                                            <site name="EDM-P9_r" pos="-0.0023 -0.0033 0.0006"/>
                                                            <site name="LFtip_r" size="0.005" pos="-0.001 -0.017 -0.003" rgba="0.8 0 0.8 1"/>
                                                          </body>
                                                        </body>
                                                      </body>
                                                    </body>
                                                  </body>
                                                </body>
                                              </body>
                                            </body>
                                          </body>
                                        </body>
                                      </body>
                                    </body>
                                  </body>
                                </body>
                              </body>
                            </body>
                          </frame>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <pair geom1="thorax_coll1" geom2="humerus_coll_r" name="humerus_coll_r_thorax_coll1_0"/>
    <pair geom1="thorax_coll1" geom2="radius_coll_r" name="radius_coll_r_thorax_coll1_1"/>
    <pair geom1="thorax_coll2" geom2="radius_coll_r" name="radius_coll_r_thorax_coll2_2"/>
    <pair geom1="thorax_coll3" geom2="radius_coll_r" name="radius_coll_r_thorax_coll3_3"/>
    <exclude body1="ulna_r" body2="radius_r"/>
    <exclude body1="radius_r" body2="firstmc_r"/>
    <exclude body1="2proxph_r" body2="3proxph_r"/>
    <exclude body1="3proxph_r" body2="4proxph_r"/>
    <exclude body1="4proxph_r" body2="5proxph_r"/>
  </contact>

  <tendon>
    <spatial name="s_glenohum_ligament" springlength="0.0448">
      <site site="s_glenohum_s_glenohum-P1_r"/>
      <geom geom="LIGhh_s_ellipsoid_s_glenohum" sidesite="LIGhh_s_ellipsoid_s_glenohum_1_sidesite_r"/>
      <site site="s_glenohum_s_glenohum-P2_r"/>
    </spatial>
    <spatial name="m_glenohum_ligament" springlength="0.0452">
      <site site="m_glenohum_m_glenohum-P1_r"/>
      <geom geom="LIGhh_mi_ellipsoid_m_glenohum" sidesite="LIGhh_mi_ellipsoid_m_glenohum_1_sidesite_r"/>
      <site site="m_glenohum_m_glenohum-P2_r"/>
    </spatial>
    <spatial name="i_glenohum_ligament" springlength="0.0421">
      <site site="i_glenohum_i_glenohum-P1_r"/>
      <geom geom="LIGhh_mi_ellipsoid_i_glenohum" sidesite="LIGhh_mi_ellipsoid_i_glenohum_1_sidesite_r"/>
      <site site="i_glenohum_i_glenohum-P2_r"/>
    </spatial>
    <spatial name="coracohum_ligament" springlength="0.0501">
      <site site="coracohum_coracohum-P1_r"/>
      <geom geom="LIGhh_s_ellipsoid_coracohum" sidesite="LIGhh_s_ellipsoid_coracohum_1_sidesite_r"/>
      <site site="coracohum_coracohum-P2_r"/>
    </spatial>
    <spatial name="DELT1_tendon" class="myoarm_upperarm_muscle" springlength="0.208974">
      <site site="DELT1_DELT1-P1_r"/>
      <site site="DELT1_DELT1-P2_r"/>
      <geom geom="DELT1hh_ellipsoid_DELT1" sidesite="DELT1hh_ellipsoid_DELT1_2_sidesite_r"/>
      <site site="DELT1_DELT1-P3_r"/>
      <site site="DELT1_DELT1-P4_r"/>
    </spatial>
    <spatial name="DELT2_tendon" class="myoarm_upperarm_muscle" springlength="0.210196">
      <site site="DELT2_DELT2-P1_r"/>
      <geom geom="delt2hum_cylinder" sidesite="delt2hum_cylinder_DELT2_1_sidesite_r"/>
      <site site="DELT2_DELT2-P2_r"/>
      <geom geom="Deltoid2_ellipsoid_DELT2" sidesite="Deltoid2_ellipsoid_DELT2_2_sidesite_r"/>
      <site site="DELT2_DELT2-P3_r"/>
      <site site="DELT2_DELT2-P4_r"/>
    </spatial>
    <spatial name="DELT3_tendon" class="myoarm_upperarm_muscle" springlength="0.15446">
      <site site="DELT3_DELT3-P1_r"/>
      <geom geom="Delt3_torus" sidesite="Delt3_torus_DELT3_1_sidesite_r"/>
      <site site="DELT3_DELT3-P2_r"/>
      <geom geom="delt3hum_ellipsoid_DELT3" sidesite="delt3hum_ellipsoid_DELT3_2_sidesite_r"/>
      <site site="DELT3_DELT3-P3_r"/>
    </spatial>
    <spatial name="SUPSP_tendon" class="myoarm_upperarm_muscle" springlength="0.119678">
      <site site="SUPSP_SUPSP-P1_r"/>
      <geom geom="SUPSP_ellipsoid_SUPSP" sidesite="SUPSP_ellipsoid_SUPSP_1_sidesite_r"/>
      <site site="SUPSP_SUPSP-P2_r"/>
      <site site="SUPSP_SUPSP-P3_r"/>
    </spatial>
    <spatial name="INFSP_tendon" class="myoarm_upperarm_muscle" springlength="0.101796">
      <site site="INFSP_INFSP-P1_r"/>
      <geom geom="infsp_new_cylinder" sidesite="infsp_new_sidesite_r"/>
      <site site="INFSP_INFSP-P2_r"/>
      <site site="INFSP_INFSP-P3_r"/>
    </spatial>
    <spatial name="SUBSC_tendon" class="myoarm_upperarm_muscle" springlength="0.109827">
      <site site="SUBSC_SUBSC-P1_r"/>
      <geom geom="SUBSCAP_ellipsoid_SUBSC" sidesite="SUBSCAP_ellipsoid_SUBSC_1_sidesite_r"/>
      <site site="SUBSC_SUBSC-P2_r"/>
      <site site="SUBSC_SUBSC-P3_r"/>
    </spatial>
    <spatial name="TMIN_tendon" class="myoarm_upperarm_muscle" springlength="0.125558">
      <site site="TMIN_TMIN-P1_r"/>
      <site site="TMIN_TMIN-P2_r"/>
      <site site="TMIN_TMIN-P3_r"/>
    </spatial>
    <spatial name="TMAJ_tendon" class="myoarm_upperarm_muscle" springlength="0.156496">
      <site site="TMAJ_TMAJ-P1_r"/>
      <geom geom="TMAJ_LAThum_cylinder" sidesite="TMAJ_LAThum_cylinder_TMAJ_1_sidesite_r"/>
      <site site="TMAJ_TMAJ-P2_r"/>
      <geom geom="LAT_TMAJ2hh_sphere" sidesite="LAT_TMAJ2hh_sphere_TMAJ_2_sidesite_r"/>
      <site site="TMAJ_TMAJ-P3_r"/>
      <site site="TMAJ_TMAJ-P4_r"/>
    </spatial>
    <spatial name="PECM1_tendon" class="myoarm_upperarm_muscle" springlength="0.155471">
      <site site="PECM1_PECM1-P1_r"/>
      <site site="PECM1_PECM1-P2_r"/>
      <geom geom="PEC1hh_ellipsoid_PECM1" sidesite="PEC1hh_ellipsoid_PECM1_2_sidesite_r"/>
      <site site="PECM1_PECM1-P3_r"/>
      <site site="PECM1_PECM1-P4_r"/>
    </spatial>
    <spatial name="PECM2_tendon" class="myoarm_upperarm_muscle" springlength="0.164047">
      <site site="PECM2_PECM2-P1_r"/>
      <geom geom="PEC12hum_cylinder" sidesite="PEC12hum_cylinder_PECM2_1_sidesite_r"/>
      <site site="PECM2_PECM2-P2_r"/>
      <geom geom="TMAJ_LAT_PEC_CORBhh_sphere"/>
      <site site="PECM2_PECM2-P3_r"/>
      <geom geom="Thorax_ellipsoid_PECM2" sidesite="Thorax_ellipsoid_PECM2_3_sidesite_r"/>
      <site site="PECM2_PECM2-P4_r"/>
    </spatial>
    <spatial name="PECM3_tendon" class="myoarm_upperarm_muscle" springlength="0.17112">
      <site site="PECM3_PECM3-P1_r"/>
      <site site="PECM3_PECM3-P2_r"/>
      <geom geom="PEC23hh_sphere"/>
      <site site="PECM3_PECM3-P3_r"/>
      <geom geom="Thorax_ellipsoid_PECM3" sidesite="Thorax_ellipsoid_PECM3_3_sidesite_r"/>
      <site site="PECM3_PECM3-P4_r"/>
    </spatial>
    <spatial name="LAT1_tendon" class="myoarm_upperarm_muscle" springlength="0.260449">
      <site site="LAT1_LAT1-P1_r"/>
      <geom geom="TMAJ_LAThum_cylinder" sidesite="TMAJ_LAThum_cylinder_LAT1_1_sidesite_r"/>
      <site site="LAT1_LAT1-P2_r"/>
      <geom geom="delt2hum_cylinder" sidesite="LAT_TMAJ2hh_sphere_LAT1_2_sidesite_r"/>
      <site site="LAT1_LAT1-P3_r"/>
      <site site="LAT1_LAT1-P4_r"/>
      <site site="LAT1_LAT1-P5_r"/>
      <site site="LAT1_LAT1-P6_r"/>
    </spatial>
    <spatial name="LAT2_tendon" class="myoarm_upperarm_muscle" springlength="0.31849">
      <site site="LAT2_LAT2-P1_r"/>
      <geom geom="TMAJ_LAThum_cylinder" sidesite="TMAJ_LAThum_cylinder_LAT2_1_sidesite_r"/>
      <site site="LAT2_LAT2-P2_r"/>
      <geom geom="delt2hum_cylinder"/>
      <site site="LAT2_LAT2-P3_r"/>
      <site site="LAT2_LAT2-P4_r"/>
      <site site="LAT2_LAT2-P5_r"/>
      <site site="LAT2_LAT2-P6_r"/>
    </spatial>
    <spatial name="LAT3_tendon" class="myoarm_upperarm_muscle" springlength="0.338277">
      <site site="LAT3_LAT3-P1_r"/>
      <geom geom="TMAJ_LAThum_cylinder" sidesite="TMAJ_LAThum_cylinder_LAT3_1_sidesite_r"/>
      <site site="LAT3_LAT3-P2_r"/>
      <geom geom="delt2hum_cylinder" sidesite="LAT_TMAJ2hh_sphere_LAT3_2_sidesite_r"/>
      <site site="LAT3_LAT3-P3_r"/>
      <site site="LAT3_LAT3-P4_r"/>
      <site site="LAT3_LAT3-P5_r"/>
      <site site="LAT3_LAT3-P6_r"/>
    </spatial>
    <spatial name="CORB_tendon" class="myoarm_upperarm_muscle" springlength="0.147618">
      <site site="CORB_CORB-P1_r"/>
      <site site="CORB_CORB-P2_r"/>
      <geom geom="TMAJ_LAT_PEC_CORBhh_sphere"/>
      <site site="CORB_CORB-P3_r"/>
    </spatial>
    <spatial name="TRIlong_tendon" class="myoarm_upperarm_muscle" springlength="0.28252">
      <site site="TRIlong_TRIlong-P1_r"/>
      <geom geom="TRIlonghh_ellipsoid_TRIlong"/>
      <site site="TRIlong_TRIlong-P1b_r"/>
      <site site="TRIlong_TRIlong-P2_r"/>
      <site site="TRIlong_TRIlong-P3_r"/>
      <site site="TRIlong_TRIlong-P4_r"/>
      <geom geom="TRI_cylinder" sidesite="TRI_cylinder_TRIlong_4_sidesite_r"/>
      <site site="TRIlong_TRIlong-P5_r"/>
    </spatial>
    <spatial name="TRIlat_tendon" class="myoarm_upperarm_muscle" springlength="0.16661">
      <site site="TRIlat_TRIlat-P1_r"/>
      <site site="TRIlat_TRIlat-P2_r"/>
      <site site="TRIlat_TRIlat-P3_r"/>
      <site site="TRIlat_TRIlat-P4_r"/>
      <geom geom="TRI_cylinder" sidesite="TRI_cylinder_TRIlat_4_sidesite_r"/>
      <site site="TRIlat_TRIlat-P5_r"/>
    </spatial>
    <spatial name="TRImed_tendon" class="myoarm_upperarm_muscle" springlength="0.154238">
      <site site="TRImed_TRImed-P1_r"/>
      <site site="TRImed_TRImed-P2_r"/>
      <site site="TRImed_TRImed-P3_r"/>
      <site site="TRImed_TRImed-P4_r"/>
      <geom geom="TRI_cylinder" sidesite="TRI_cylinder_TRImed_4_sidesite_r"/>
      <site site="TRImed_TRImed-P5_r"/>
    </spatial>
    <spatial name="ANC_tendon" class="myoarm_upperarm_muscle" springlength="0.0215049">
      <site site="ANC_ANC-P1_r"/>
      <geom geom="ANC_ellipsoid_ANC" sidesite="ANC_ellipsoid_ANC_1_sidesite_r"/>
      <site site="ANC_ANC-P2_r"/>
    </spatial>
    <spatial name="SUP_tendon" class="myoarm_upperarm_muscle" springlength="0.0639261">
      <site site="SUP_SUP-P1_r"/>
      <site site="SUP_SUP-P2_r"/>
      <geom geom="SUP_cylinder" sidesite="SUP_cylinder_SUP_2_sidesite_r"/>
      <site site="SUP_SUP-P3_r"/>
    </spatial>
    <spatial name="BIClong_tendon" class="myoarm_upperarm_muscle" springlength="0.42888">
      <site site="BIClong_BIClong-P1_r"/>
      <site site="BIClong_BIClong-P2_r"/>
      <geom geom="BIClong_ellipsoid_BIClong" sidesite="BIClong_ellipsoid_BIClong_2_sidesite_r"/>
      <site site="BIClong_BIClong-P3_r"/>
      <site site="BIClong_BIClong-P4_r"/>
      <site site="BIClong_BIClong-P5_r"/>
      <site site="BIClong_BIClong-P6_r"/>
      <site site="BIClong_BIClong-P7_r"/>
      <site site="BIClong_BIClong-P8_r"/>
      <site site="BIClong_BIClong-P10_r"/>
      <site site="BIClong_BIClong-P11_r"/>
    </spatial>
    <spatial name="BICshort_tendon" class="myoarm_upperarm_muscle" springlength="0.348521">
      <site site="BICshort_BICshort-P1_r"/>
      <site site="BICshort_BICshort-P2_r"/>
      <site site="BICshort_BICshort-P3_r"/>
      <site site="BICshort_BICshort-P4_r"/>
      <site site="BICshort_BICshort-P5_r"/>
      <geom geom="Elbow_BIC_BRD_ellipsoid_BICshort" sidesite="Elbow_BIC_BRD_ellipsoid_BICshort_5_sidesite_r"/>
      <site site="BICshort_BICshort-P6_r"/>
      <site site="BICshort_BICshort-P7_r"/>
    </spatial>
    <spatial name="BRA_tendon" class="myoarm_upperarm_muscle" springlength="0.14245">
      <site site="BRA_BRA-P1_r"/>
      <geom geom="TRI_cylinder" sidesite="TRI_site_BRA_side_r"/>
      <site site="BRA_BRA-P4_r"/>
    </spatial>
    <spatial name="BRD_tendon" class="myoarm_upperarm_muscle" springlength="0.331035">
      <site site="BRD_BRD-P1_r"/>
      <geom geom="ElbowBICBRD_ellipsoid_wrap" sidesite="Elbow_BIC_BRD_ellipsoid_BICshort_5_sidesite_r"/>
      <site site="BRD_BRD-P2_r"/>
      <site site="BRD_BRD-P3_r"/>
    </spatial>
    <spatial name="ECRL_tendon" class="myoarm_forearm_muscle" springlength="0.332394">
      <site site="ECRL-P1_r"/>
      <geom geom="Elbow_PT_ECRL_wrap" sidesite="Elbow_PT_ECRL_site_ECRL_side_r"/>
      <site site="ECRL-P2_r"/>
      <site site="ECRL-P3_r"/>
      <geom geom="ECRL_torus_wrap" sidesite="ECRL_torus_site_ECRL_side_r"/>
      <site site="ECRL-P4_r"/>
    </spatial>
    <spatial name="ECRB_tendon" class="myoarm_forearm_muscle" springlength="0.285604">
      <site site="ECRB-P1_r"/>
      <site site="ECRB-P2_r"/>
      <site site="ECRB-P3_r"/>
      <geom geom="ECRB_torus_wrap" sidesite="ECRB_torus_site_ECRB_side_r"/>
      <site site="ECRB-P4_r"/>
    </spatial>
    <spatial name="ECU_tendon" class="myoarm_forearm_muscle" springlength="0.290455">
      <site site="ECU-P1_r"/>
      <site site="ECU-P2_r"/>
      <site site="ECU-P3_r"/>
      <site site="ECU-P4_r"/>
      <site site="ECU-P5_r"/>
      <geom geom="ECU_torus_wrap" sidesite="ECU_torus_site_ECU_side_r"/>
      <site site="ECU-P6_r"/>
    </spatial>
    <spatial name="FCR_tendon" class="myoarm_forearm_muscle" springlength="0.311021">
      <site site="FCR-P1_r"/>
      <geom geom="Elbow_PT_FCU_wrap" sidesite="Elbow_PT_FCU_site_FCU_side_r"/>
      <site site="FCR-P2_r"/>
      <geom geom="FCR_torus_wrap" sidesite="FCR_torus_site_FCR_side_r"/>
      <site site="FCR-P3_r"/>
    </spatial>
    <spatial name="FCU_tendon" class="myoarm_forearm_muscle" springlength="0.31357">
      <site site="FCU-P1_r"/>
      <geom geom="Elbow_PT_FCU_wrap" sidesite="Elbow_PT_FCU_site_FCU_side_r"/>
      <site site="FCU-P2_r"/>
      <site site="FCU-P3_r"/>
      <site site="FCU-P4_r"/>
      <site site="FCU-P5_r"/>
    </spatial>
    <spatial name="PL_tendon" class="myoarm_forearm_muscle" springlength="0.33705">
      <site site="PL-P1_r"/>
      <geom geom="Elbow_PT_FCU_wrap" sidesite="Elbow_PT_FCU_site_FCU_side_r"/>
      <site site="PL-P2_r"/>
      <site site="PL-P3_r"/>
      <site site="PL-P4_r"/>
    </spatial>
    <spatial name="PT_tendon" class="myoarm_forearm_muscle" springlength="0.155824">
      <site site="PT-P1_r"/>
      <geom geom="Elbow_PT_FCU_wrap" sidesite="Elbow_PT_FCU_site_FCU_side_r"/>
      <site site="PT-P2_r"/>
      <site site="PT-P3_r"/>
      <site site="PT-P4_r"/>
      <site site="PT-P5_r"/>
    </spatial>
    <spatial name="PQ_tendon" class="myoarm_forearm_muscle" springlength="0.0312828">
      <site site="PQ-P1_r"/>
      <geom geom="PQ2_wrap" sidesite="PQ2_site_PQ_side_r"/>
      <site site="PQ-P2_r"/>
    </spatial>
  </tendon>

  <equality>
    <joint name="sternoclavicular_r2_con_r" joint1="sternoclavicular_r2_r" joint2="shoulder_elv_r" polycoef="0 -0.242 0 0 0" solimp="0.9999 0.9999"/>
    <joint name="sternoclavicular_r3_con_r" joint1="sternoclavicular_r3_r" joint2="shoulder_elv_r" polycoef="0 0.1025 0 0 0" solimp="0.9999 0.9999"/>
    <joint name="unrotscap_r2_con_r" joint1="unrotscap_r2_r" joint2="shoulder_elv_r" polycoef="0 0.242 0 0 0" solimp="0.9999 0.9999"/>
    <joint name="unrotscap_r3_con_r" joint1="unrotscap_r3_r" joint2="shoulder_elv_r" polycoef="0 -0.1025 0 0 0" solimp="0.9999 0.9999"/>
    <joint name="acromioclavicular_r1_con_r" joint1="acromioclavicular_r1_r" joint2="shoulder_elv_r" polycoef="0 0.178 0 0 0" solimp="0.9999 0.9999"/>
    <joint name="acromioclavicular_r2_con_r" joint1="acromioclavicular_r2_r" joint2="shoulder_elv_r" polycoef="0 -0.049 0 0 0" solimp="0.9999 0.9999"/>
    <joint name="acromioclavicular_r3_con_r" joint1="acromioclavicular_r3_r" joint2="shoulder_elv_r" polycoef="0 0.396 0 0 0" solimp="0.9999 0.9999"/>
    <joint name="unrothum_r1_con_r" joint1="unrothum_r1_r" joint2="shoulder_elv_r" polycoef="0 -0.178 0 0 0" solimp="0.9999 0.9999"/>
    <joint name="unrothum_r2_con_r" joint1="unrothum_r2_r" joint2="shoulder_elv_r" polycoef="0 0.049 0 0 0" solimp="0.9999 0.9999"/>
    <joint name="unrothum_r3_con_r" joint1="unrothum_r3_r" joint2="shoulder_elv_r" polycoef="0 -0.396 0 0 0" solimp="0.9999 0.9999"/>
    <joint name="shoulder1_r2_con_r" joint1="shoulder1_r2_r" joint2="elv_angle_r" polycoef="0 -1 0 0 0" solimp="0.9999 0.9999"/>
  </equality>

  <actuator>
    <general name="DELT1" class="myoarm_upperarm_muscle" tendon="DELT1_tendon" lengthrange="0.123363 0.240922" gainprm="0.33707 1.53316 1051.85 1 0 1.8 10 0.518315 1.4" biasprm="0.33707 1.53316 1051.85 1 0 1.8 10 0.518315 1.4"/>
    <general name="DELT2" class="myoarm_upperarm_muscle" tendon="DELT2_tendon" lengthrange="0.14984 0.207283" gainprm="0.110248 1.27804 909.342 1 0 1.8 10 1.73447 1.4" biasprm="0.110248 1.27804 909.342 1 0 1.8 10 1.73447 1.4"/>
    <general name="DELT3" class="myoarm_upperarm_muscle" tendon="DELT3_tendon" lengthrange="0.0701623 0.192737" gainprm="0.236598 1.33978 163.23 1 0 1.8 10 0.873711 1.4" biasprm="0.236598 1.33978 163.23 1 0 1.8 10 0.873711 1.4"/>
    <general name="SUPSP" class="myoarm_upperarm_muscle" tendon="SUPSP_tendon" lengthrange="0.0802709 0.142442" gainprm="0.759864 1.45381 339.132 1 0 1.8 10 0.436943 1.4" biasprm="0.305222 1.50664 496.738 1 0 1.8 10 0.288421 1.4"/>
    <general name="INFSP" class="myoarm_upperarm_muscle" tendon="INFSP_tendon" lengthrange="0.0683206 0.15287" gainprm="0.622412 1.44899 2150.71 1 0 1.8 10 0.429583 1.4" biasprm="0.622412 1.44899 2150.71 1 0 1.8 10 0.429583 1.4"/>
    <general name="SUBSC" class="myoarm_upperarm_muscle" tendon="SUBSC_tendon" lengthrange="0.0871706 0.138301" gainprm="0.697966 1.36281 1174.3 1 0 1.8 10 0.653193 1.4" biasprm="0.697966 1.36281 1174.3 1 0 1.8 10 0.653193 1.4"/>
    <general name="TMIN" class="myoarm_upperarm_muscle" tendon="TMIN_tendon" lengthrange="0.107634 0.196342" gainprm="0.73477 1.3801 539 1 0 1.8 10 1.25396 1.4" biasprm="0.73477 1.3801 539 1 0 1.8 10 1.25396 1.4"/>
    <general name="TMAJ" class="myoarm_upperarm_muscle" tendon="TMAJ_tendon" lengthrange="0.146328 0.243646" gainprm="0.577355 1.30849 288 1 0 1.8 10 0.819968 1.4" biasprm="0.577355 1.30849 288 1 0 1.8 10 0.819968 1.4"/>
    <general name="PECM1" class="myoarm_upperarm_muscle" tendon="PECM1_tendon" lengthrange="0.11622 0.172236" gainprm="0.960131 1.25668 335.746 1 0 1.8 10 0.948201 1.4" biasprm="0.960131 1.25668 335.746 1 0 1.8 10 0.948201 1.4"/>
    <general name="PECM2" class="myoarm_upperarm_muscle" tendon="PECM2_tendon" lengthrange="0.143031 0.26756" gainprm="0.491843 1.46175 570.669 1 0 1.8 10 0.321921 1.4" biasprm="0.491843 1.46175 570.669 1 0 1.8 10 0.321921 1.4"/>
    <general name="PECM3" class="myoarm_upperarm_muscle" tendon="PECM3_tendon" lengthrange="0.167005 0.297832" gainprm="0.314624 1.43381 418.121 1 0 1.8 10 0.649603 1.4" biasprm="0.314624 1.43381 418.121 1 0 1.8 10 0.649603 1.4"/>
    <general name="LAT1" class="myoarm_upperarm_muscle" tendon="LAT1_tendon" lengthrange="0.377294 0.45406" gainprm="0.522816 1.50837 335.3 1 0 1.8 10 0.163018 1.4" biasprm="0.522816 1.50837 335.3 1 0 1.8 10 0.163018 1.4"/>
    <general name="LAT2" class="myoarm_upperarm_muscle" tendon="LAT2_tendon" lengthrange="0.320374 0.459133" gainprm="0.964571 1.31615 535.42 1 0 1.8 10 0.546803 1.4" biasprm="0.964571 1.31615 535.42 1 0 1.8 10 0.546803 1.4"/>
    <general name="LAT3" class="myoarm_upperarm_muscle" tendon="LAT3_tendon" lengthrange="0.369693 0.493048" gainprm="0.613008 1.41778 179.495 1 0 1.8 10 0.281095 1.4" biasprm="0.613008 1.41778 179.495 1 0 1.8 10 0.281095 1.4"/>
    <general name="CORB" class="myoarm_upperarm_muscle" tendon="CORB_tendon" lengthrange="0.136913 0.381615" gainprm="0.583243 1.36819 172.994 1 0 1.8 10 0.261906 1.4" biasprm="0.583243 1.36819 172.994 1 0 1.8 10 0.261906 1.4"/>
    <general name="TRIlong" class="myoarm_upperarm_muscle" tendon="TRIlong_tendon" lengthrange="0.244705 0.39348" gainprm="0.692589 1.5232 670.069 1 0 1.8 10 1.87109 1.4" biasprm="0.692589 1.5232 670.069 1 0 1.8 10 1.87109 1.4"/>
    <general name="TRIlat" class="myoarm_upperarm_muscle" tendon="TRIlat_tendon" lengthrange="0.16661 0.214704" gainprm="0.53832 1.29451 682.224 1 0 1.8 10 1.16899 1.4" biasprm="0.53832 1.29451 682.224 1 0 1.8 10 1.16899 1.4"/>
    <general name="TRImed" class="myoarm_upperarm_muscle" tendon="TRImed_tendon" lengthrange="0.154238 0.202332" gainprm="0.445238 1.38156 660.895 1 0 1.8 10 1.18143 1.4" biasprm="0.445238 1.38156 660.895 1 0 1.8 10 1.18143 1.4"/>
    <general name="ANC" class="myoarm_upperarm_muscle" tendon="ANC_tendon" lengthrange="0.0215049 0.047622" gainprm="0.1 1.10666 262.904 1 0 1.8 10 0.450635 1.4" biasprm="0.1 1.10666 262.904 1 0 1.8 10 0.450635 1.4"/>
    <general name="SUP" class="myoarm_upperarm_muscle" tendon="SUP_tendon" lengthrange="0.0500531 0.0752479" gainprm="0.759864 1.45381 339.132 1 0 1.8 10 0.436943 1.4" biasprm="0.759864 1.45381 339.132 1 0 1.8 10 0.436943 1.4"/>
    <general name="BIClong" class="myoarm_upperarm_muscle" tendon="BIClong_tendon" lengthrange="0.314572 0.480222" gainprm="0.297699 1.6 421.718 1 0 1.8 10 1.1404 1.4" biasprm="0.297699 1.6 421.718 1 0 1.8 10 1.1404 1.4"/>
    <general name="BICshort" class="myoarm_upperarm_muscle" tendon="BICshort_tendon" lengthrange="0.268189 0.449579" gainprm="0.486445 1.50858 270.82 1 0 1.8 10 1.80875 1.4" biasprm="0.486445 1.50858 270.82 1 0 1.8 10 1.80875 1.4"/>
    <general name="BRA" class="myoarm_upperarm_muscle" tendon="BRA_tendon" lengthrange="0.105976 0.14593" gainprm="0.526201 1.21956 1168.76 1 0 1.8 10 0.920725 1.4" biasprm="0.526201 1.21956 1168.76 1 0 1.8 10 0.920725 1.4"/>
    <general name="BRD" class="myoarm_upperarm_muscle" tendon="BRD_tendon" lengthrange="0.200364 0.32774" gainprm="0.130305 1.37938 272.486 1 0 1.8 10 0.93764 1.4" biasprm="0.130305 1.37938 272.486 1 0 1.8 10 0.93764 1.4"/>
    <general name="ECRL" class="myoarm_forearm_muscle" tendon="ECRL_tendon" lengthrange="0.313191 0.341072" gainprm="0.75 1.05 337.3" biasprm="0.75 1.05 337.3"/>
    <general name="ECRB" class="myoarm_forearm_muscle" tendon="ECRB_tendon" lengthrange="0.26997 0.301495" gainprm="0.75 1.05 252.2" biasprm="0.75 1.05 252.2"/>
    <general name="ECU" class="myoarm_forearm_muscle" tendon="ECU_tendon" lengthrange="0.279041 0.306754" gainprm="0.75 1.05 192.9" biasprm="0.75 1.05 192.9"/>
    <general name="FCR" class="myoarm_forearm_muscle" tendon="FCR_tendon" lengthrange="0.295866 0.331494" gainprm="0.75 1.05 407.9" biasprm="0.75 1.05 407.9"/>
    <general name="FCU" class="myoarm_forearm_muscle" tendon="FCU_tendon" lengthrange="0.293357 0.332707" gainprm="0.75 1.05 479.8" biasprm="0.75 1.05 479.8"/>
    <general name="PL" class="myoarm_forearm_muscle" tendon="PL_tendon" lengthrange="0.311593 0.362396" gainprm="0.75 1.05 101" biasprm="0.75 1.05 101"/>
    <general name="PT" class="myoarm_forearm_muscle" tendon="PT_tendon" lengthrange="0.147243 0.170204" gainprm="0.75 1.05 557.2" biasprm="0.75 1.05 557.2"/>
    <general name="PQ" class="myoarm_forearm_muscle" tendon="PQ_tendon" lengthrange="0.0220792 0.0371669" gainprm="0.75 1.05 284.7" biasprm="0.75 1.05 284.7"/>
  </actuator>
</mujoco>
