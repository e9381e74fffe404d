# The course site. docs/build_docs.py stages its input (the expanded pages, docs/images and a
# copy of MathJax) in <build dir>/docs/src and copies this file beside it, so the paths below
# are relative to <build dir>/docs. Build: cmake --build --preset default --target docs
site_name: Approaching Photorealism in Vulkan
site_description: A Vulkan sample suite that teaches lighting, one sample per lecture topic
docs_dir: src
site_dir: site
use_directory_urls: false
strict: true

theme:
  name: material
  # No web fonts: everything the site needs is in it, nothing is fetched.
  font: false
  features: []

markdown_extensions:
  - tables
  - attr_list
  - md_in_html
  - admonition
  - pymdownx.highlight
  - pymdownx.superfences
  - pymdownx.arithmatex:
      generic: true

extra_javascript:
  - javascripts/mathjax-config.js
  - mathjax/MathJax.js?config=TeX-AMS_CHTML
