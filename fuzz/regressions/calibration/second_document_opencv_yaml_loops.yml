%YAML:1.0
---»imadt: f:q.0
---
--
---eM--1.