<?xml version="1.0" encoding="utf-8"?>
<!-- sss-volpath.xml with a rough boundary: Jensen et al. 2001's skin1 rendered as a
     participating medium by volpath, the ground truth for the subsurface plugin's rough
     boundary (sss-dipole-rough.xml is the same scene with the diffusion BSSRDF).
     A sphere of radius 4 mm in scene units of millimetres, a rough dielectric boundary
     (Beckmann, alpha 0.3, ior 1.33) holding a homogeneous, isotropic medium with sigma_s = sigma_s' (g = 0) and
     sigma_a, i.e. sigma_t = (0.772, 1.05, 1.49) mm^-1 (optical radius 3 to 6) and albedo
     (0.959, 0.838, 0.678). Full transport (max_depth -1); shadow rays from inside the
     dielectric are useless and turned off. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="-1"/>

    <integrator type="volpath">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="30"/>
        <transform name="to_world"><lookat origin="0, 12, 30" target="0, 3.5, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world"><scale value="40"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.4"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="8" y="5"/><rotate x="1" angle="60"/><translate x="-6" y="16" z="8"/></transform>
        <emitter type="area"><rgb name="radiance" value="4"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.2"/></emitter>

    <shape type="sphere">
        <point name="center" value="0, 4.02, 0"/><float name="radius" value="4"/>
        <bsdf type="roughdielectric"><float name="alpha" value="0.3"/><float name="int_ior" value="1.33"/></bsdf>
        <medium type="homogeneous" name="interior">
            <rgb name="sigma_t" value="0.518121, 0.704698, 1"/><float name="scale" value="1.49"/>
            <rgb name="albedo" value="0.958549, 0.838095, 0.677852"/>
            <boolean name="sample_emitters" value="false"/>
        </medium>
    </shape>
</scene>
