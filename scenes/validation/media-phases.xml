<?xml version="1.0" encoding="utf-8"?>
<!-- The phase functions beyond hg, rendered by volpath: three fog balls behind null boundaries,
     lit from behind and above so that forward and backward scattering look different. Left:
     rayleigh; middle: tabphase, a forward-peaked table with a small back lobe; right:
     blendphase, 0.4 rayleigh + 0.6 hg (g = 0.7), the nested phases taken in name order. A
     diffuse floor, a rectangular area light behind the balls and a dim uniform sky. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="6"/>

    <integrator type="volpath">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 1.6, 7" target="0, 0.8, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world"><scale value="6"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="3" y="1.2"/><rotate x="1" angle="30"/><translate y="3.5" z="-2.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="6"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.1"/></emitter>

    <shape type="sphere">
        <point name="center" value="-1.9, 0.9, 0"/><float name="radius" value="0.8"/>
        <bsdf type="null"/>
        <medium type="homogeneous" name="interior">
            <float name="sigma_t" value="1.5"/><rgb name="albedo" value="0.9, 0.85, 0.8"/>
            <phase type="rayleigh"/>
        </medium>
    </shape>
    <shape type="sphere">
        <point name="center" value="0, 0.9, 0"/><float name="radius" value="0.8"/>
        <bsdf type="null"/>
        <medium type="homogeneous" name="interior">
            <float name="sigma_t" value="1.5"/><rgb name="albedo" value="0.9"/>
            <phase type="tabphase"><string name="values" value="0.3, 0.2, 0.15, 0.2, 0.4, 0.9, 2, 5"/></phase>
        </medium>
    </shape>
    <shape type="sphere">
        <point name="center" value="1.9, 0.9, 0"/><float name="radius" value="0.8"/>
        <bsdf type="null"/>
        <medium type="homogeneous" name="interior">
            <float name="sigma_t" value="1.5"/><rgb name="albedo" value="0.8, 0.85, 0.9"/>
            <phase type="blendphase">
                <float name="weight" value="0.6"/>
                <phase type="rayleigh" name="phase_0"/>
                <phase type="hg" name="phase_1"><float name="g" value="0.7"/></phase>
            </phase>
        </medium>
    </shape>
</scene>
