<?xml version="1.0" encoding="utf-8"?>
<!-- sss-dipole.xml with the subsurface plugin's rough boundary (Beckmann, alpha 0.3): the same
     scene as sss-volpath-rough.xml, whose volpath render is the ground truth.
     Sphere radius 4 mm in scene units of millimetres, boundary ior 1.33. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="-1"/>

    <integrator type="path">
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
        <bsdf type="subsurface"><string name="material" value="skin1"/><float name="int_ior" value="1.33"/><float name="alpha" value="0.3"/></bsdf>
    </shape>
</scene>
