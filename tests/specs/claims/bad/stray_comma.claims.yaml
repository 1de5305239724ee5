# A stray comma: yaml-cpp 0.7 LoadAll loops forever on it (jbeder/yaml-cpp#1040).
,
