#include <simcore/tools/tool_def.h>

#include <simcore/definition_error.h>

namespace simcore {

ToolDef defaultForcepsDef() { return ToolDef{}; }

ToolDef defaultNeedleHolderDef()
{
    ToolDef d;
    d.kind = ToolKind::NeedleHolder;
    d.name = "needle_holder";
    d.jawLength_mm = 2.0;
    d.jawWidth_mm = 0.7;
    d.jawThickness_mm = 0.35;
    d.maxOpening_deg = 25.0;
    d.graspClosure = 0.3;
    d.graspMargin_mm = 0.02;
    return d;
}

ToolDef defaultMicroScissorsDef()
{
    ToolDef d;
    d.kind = ToolKind::MicroScissors;
    d.name = "micro_scissors";
    d.jawLength_mm = 4.0;
    d.jawWidth_mm = 0.4;
    d.jawThickness_mm = 0.2;
    d.maxOpening_deg = 40.0;
    d.graspClosure = 0.0;  // scissors cut, they do not grasp
    d.graspMargin_mm = 0.0;
    return d;
}

ToolDef defaultToolDef(ToolKind kind)
{
    switch (kind) {
    case ToolKind::Forceps: return defaultForcepsDef();
    case ToolKind::NeedleHolder: return defaultNeedleHolderDef();
    case ToolKind::MicroScissors: return defaultMicroScissorsDef();
    }
    return defaultForcepsDef();
}

void validate(const ToolDef& d)
{
    auto positive = [](double v, const char* field, double max) {
        if (!(v > 0.0 && v <= max))
            throw DefinitionError(std::string("ToolDef.") + field, "must be in (0, " + std::to_string(max) + "], got " + std::to_string(v));
    };
    positive(d.jawLength_mm, "jawLength_mm", 50.0);
    positive(d.jawWidth_mm, "jawWidth_mm", 20.0);
    positive(d.jawThickness_mm, "jawThickness_mm", 20.0);
    positive(d.maxOpening_deg, "maxOpening_deg", 120.0);
    positive(d.shaftLength_mm, "shaftLength_mm", 500.0);
    positive(d.shaftWidth_mm, "shaftWidth_mm", 50.0);
    if (!(d.graspClosure >= 0.0 && d.graspClosure < 1.0)) throw DefinitionError("ToolDef.graspClosure", "must be in [0, 1)");
    if (!(d.graspMargin_mm >= 0.0 && d.graspMargin_mm < d.jawLength_mm))
        throw DefinitionError("ToolDef.graspMargin_mm", "must be in [0, jawLength_mm)");
}

}  // namespace simcore
