<?xml version="1.0" encoding="utf-8"?>
<!-- scenes/validation/caustic-small.xml rendered by sppm with the settings of docs/validation.md's speed figure: 20000 photons per pass and initial radius 0.2 (pc and r0 override them). The passes are the sample count. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="4"/>

    <default name="pc" value="20000"/><default name="r0" value="0.2"/><integrator type="sppm"><integer name="photon_count" value="$pc"/><float name="initial_radius" value="$r0"/>
        <integer name="max_depth" value="$max_depth"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="35"/>
        <transform name="to_world"><lookat origin="0, 3.5, 4" target="0, 0.3, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="0, 1, 0"/><float name="radius" value="0.6"/>
        <bsdf type="dielectric"/>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.1"/></emitter>
    <shape type="sphere">
        <point name="center" value="0.6, 4, 0.2"/><float name="radius" value="0.15"/>
        <emitter type="area"><rgb name="radiance" value="300"/></emitter>
    </shape>
</scene>
