// Stand-in for LIGGGHTS's generated list of normal models (style_normal_model.h), which the
// packaged headers include but do not ship. The list only defines integer constants
// naming each model; pair_gran_proxy.h needs the file to compile and none of the
// constants: an empty list changes no class layout (docs/liggghts_facts.md).
