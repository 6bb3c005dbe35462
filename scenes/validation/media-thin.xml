<?xml version="1.0" encoding="utf-8"?>
<!-- A translucent object with thin parts, rendered by volpath: one medium (sigma_t 8, albedo up
     to 0.95, hg g = 0.3), declared once and referenced, fills a thin plate (0.08 thick,
     optical thickness 0.64) and a thick block (optical thickness 8) beside it, both smooth
     dielectrics (ior 1.4). Backlit by a rectangular area light, with a dim uniform sky, on a
     diffuse floor: the plate glows through, the block only near its edges. Both float 0.02
     above the floor: faces lying in the floor plane would make the image depend on how each
     renderer breaks ties between coplanar hits. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="6"/>

    <integrator type="volpath">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="34"/>
        <transform name="to_world"><lookat origin="1.5, 2, 6" target="0, 0.6, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <medium type="homogeneous" id="wax">
        <float name="sigma_t" value="8"/><rgb name="albedo" value="0.95, 0.9, 0.8"/>
        <phase type="hg"><float name="g" value="0.3"/></phase>
    </medium>

    <shape type="rectangle">
        <transform name="to_world"><scale value="6"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="2.5" y="1.5"/><rotate x="1" angle="20"/><translate y="2.2" z="-2.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="5"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.2"/></emitter>

    <shape type="cube">
        <transform name="to_world"><scale x="0.6" y="0.7" z="0.04"/><rotate y="1" angle="20"/><translate x="-0.8" y="0.72"/></transform>
        <bsdf type="dielectric"><float name="int_ior" value="1.4"/></bsdf>
        <ref name="interior" id="wax"/>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.5"/><rotate y="1" angle="-25"/><translate x="0.7" y="0.52"/></transform>
        <bsdf type="dielectric"><float name="int_ior" value="1.4"/></bsdf>
        <ref name="interior" id="wax"/>
    </shape>
</scene>
