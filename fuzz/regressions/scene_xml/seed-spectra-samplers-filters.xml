<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sensor type="perspective">
        <sampler type="multijitter"><integer name="sample_count" value="10"/></sampler>
        <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/>
            <rfilter type="lanczos"><integer name="lobes" value="2"/></rfilter></film>
    </sensor>
    <shape type="sphere">
        <bsdf type="diffuse">
            <spectrum type="irregular" name="reflectance">
                <string name="wavelengths" value="400, 550, 700"/><string name="values" value="0.1 0.5 0.9"/>
            </spectrum>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <emitter type="area">
            <spectrum type="blackbody" name="radiance"><float name="temperature" value="3000"/></spectrum>
        </emitter>
    </shape>
    <emitter type="constant"><spectrum type="d65" name="radiance"><float name="scale" value="0.5"/></spectrum></emitter>
</scene>
