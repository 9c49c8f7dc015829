"""Compose babble's myoArm from MyoSuite's `myoarm_r` and write it as one MJCF file.

    python datasets/myoarm/compose.py datasets/myoarm/myoarm.xml

needs `pip install mujoco==3.17.0 myo-sim==0.2.4` (tests/run's venv has both). The
result is what `[arm.mujoco] model = "datasets/myoarm/myoarm.xml"` opens:

- MyoSuite's right arm on its fixed, passive torso (`myo_sim.load_spec("myoarm_r")`);
- the fingers and thumb fixed (their 20 joints deleted: each body then moves with
  its parent), the 31 hand muscles and their tendons removed: 32 shoulder, elbow and
  forearm muscles, 7 independent DoF (11 shoulder-girdle joints follow through the
  model's own equality constraints);
- the meshes left out, so the file opens without myo-sim: they are drawn shapes only
  (no collisions); the four bodies whose mass came from a mesh (neck, head, lunate,
  capitate) get that mass and inertia written out.

The script checks that the written file compiles to the same physics as the composed
model (every mass, inertia, length and parameter to the 6 digits MJCF keeps, and a
hand that settles within 1 µm of the same place under the same commands).
"""

import importlib.metadata
import re
import sys
import warnings
from pathlib import Path

import mujoco
import myo_sim
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tests" / "peers"))
from results import record  # noqa: E402

# The muscles kept, in myoarm_r's order: shoulder (DELT1..CORB), elbow (TRI..BRD),
# forearm and wrist (ECRL..PQ).
MUSCLES = [
    "DELT1", "DELT2", "DELT3", "SUPSP", "INFSP", "SUBSC", "TMIN", "TMAJ", "PECM1", "PECM2",
    "PECM3", "LAT1", "LAT2", "LAT3", "CORB", "TRIlong", "TRIlat", "TRImed", "ANC", "SUP",
    "BIClong", "BICshort", "BRA", "BRD", "ECRL", "ECRB", "ECU", "FCR", "FCU", "PL", "PT", "PQ",
]
# The joints kept: the shoulder girdle's (driven by equality constraints), the
# shoulder's, the elbow's, the forearm's and the wrist's.
JOINTS = [
    "sternoclavicular_r2_r", "sternoclavicular_r3_r", "unrotscap_r3_r", "unrotscap_r2_r",
    "acromioclavicular_r2_r", "acromioclavicular_r3_r", "acromioclavicular_r1_r",
    "unrothum_r1_r", "unrothum_r3_r", "unrothum_r2_r", "elv_angle_r", "shoulder_elv_r",
    "shoulder1_r2_r", "shoulder_rot_r", "elbow_flexion_r", "pro_sup_r", "deviation_r", "flexion_r",
]


def composed():
    spec = myo_sim.load_spec("myoarm_r")
    for joint in [j.name for j in spec.joints if j.name not in JOINTS]:
        spec.delete(spec.joint(joint))
    for actuator in [a.name for a in spec.actuators if a.name not in MUSCLES]:
        a = spec.actuator(actuator)
        tendon = spec.tendon(a.target)
        spec.delete(a)
        if tendon is not None:
            spec.delete(tendon)
    return spec


def without_meshes(spec, reference):
    for i in range(1, reference.nbody):
        body = spec.body(reference.body(i).name)
        body.mass = float(reference.body_mass[i])
        body.ipos = reference.body_ipos[i].copy()
        body.iquat = reference.body_iquat[i].copy()
        body.inertia = reference.body_inertia[i].copy()
        body.fullinertia = [float("nan")] * 6
        body.explicitinertial = True
    for geom in list(spec.geoms):
        if geom.type == mujoco.mjtGeom.mjGEOM_MESH:
            spec.delete(geom)
    for mesh in list(spec.meshes):
        spec.delete(mesh)
    files = [t.name for t in spec.textures if t.file]
    for texture in list(spec.textures):
        if texture.file:
            spec.delete(texture)
    for material in spec.materials:
        material.textures = ["" if t in files else t for t in material.textures]
    spec.modelname = "babble-myoarm"


def xml_of(spec):
    text = spec.to_xml()
    # The attached arm's defaults come out as a nested <default> without a class,
    # which MJCF refuses: name it (the classes inside keep their names and parents).
    text, n = re.subn(r"<default>(?=\s*\n\s*<geom contype)", '<default class="myoarm_base">', text)
    assert n == 1, f"expected one unnamed nested default, found {n}"
    text = re.sub(r'\s(meshdir|texturedir)="[^"]*"', "", text)
    header = (
        f"<!-- babble's myoArm: composed by datasets/myoarm/compose.py from myo-sim {importlib.metadata.version('myo-sim')} "
        f"(MyoSuite, Apache-2.0, datasets/myoarm/LICENSE) with MuJoCo {mujoco.__version__}. -->\n"
    )
    return header + text


def settle(model, commands):
    model.opt.timestep = 0.01
    model.opt.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    data = mujoco.MjData(model)
    site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, "S_grasp_r")
    out = []
    for command in commands:
        data.ctrl[:] = command
        for _ in range(600):
            mujoco.mj_step(model, data)
        mujoco.mj_kinematics(model, data)
        out.append(data.site_xpos[site].copy())
    return np.array(out)


def main(out):
    warnings.simplefilter("ignore")  # myo-sim's note about attaching with an empty prefix
    mujoco.set_mju_user_warning(lambda message: None)  # else MuJoCo writes MUJOCO_LOG.TXT here
    spec = composed()
    reference = spec.compile()
    assert (reference.nu, reference.njnt) == (32, 18), (reference.nu, reference.njnt)
    without_meshes(spec, reference)
    in_memory = spec.compile()
    text = xml_of(spec)
    written = mujoco.MjModel.from_xml_string(text)
    # Masses against the model with meshes; shapes against the one without them.
    for model, fields in [
        (reference, ["body_mass", "body_inertia", "body_ipos", "jnt_range", "actuator_gainprm",
                     "actuator_biasprm", "actuator_length0", "tendon_lengthspring", "site_pos"]),
        (in_memory, ["geom_size", "geom_pos", "geom_type"]),
    ]:
        for field in fields:
            a, b = getattr(model, field), getattr(written, field)
            assert a.shape == b.shape and np.allclose(a, b, rtol=1e-5, atol=1e-6), field
    assert np.array_equal(in_memory.geom_contype, written.geom_contype)
    assert np.array_equal(in_memory.geom_conaffinity, written.geom_conaffinity)
    commands = np.random.default_rng(1).random((6, 32))
    gap = np.abs(settle(reference, commands) - settle(written, commands)).max()
    assert gap < 1e-6, f"the written model's hand is {gap} m from the composed one's"
    with open(out, "w") as f:
        f.write(text)
    print(f"{out}: {written.nu} muscles, {written.njnt} joints, {written.nbody} bodies; hand within {gap:.1e} m")
    record("compose", muscles=int(written.nu), joints=int(written.njnt), bodies=int(written.nbody),
           commands=len(commands), gap_m=float(gap), bytes=len(text.encode()))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "myoarm.xml")
